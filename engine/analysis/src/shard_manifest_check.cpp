#include "shard_manifest_check.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>

#include "usvsim/metrics.hpp"

namespace usvsim {

namespace {

using nlohmann::json;

// One JSON object of the manifest and its place ("runs[3].metrics"), for the messages.
class Fields {
 public:
  Fields(const json& j, std::string where, const std::string& file)
      : j_(j), where_(std::move(where)), file_(file) {
    if (!j_.is_object()) fail(where_.empty() ? "the manifest" : where_, "expected an object");
  }

  const json& at(const char* key) const {
    const auto it = j_.find(key);
    if (it == j_.end()) fail(name(key), "missing");
    return *it;
  }
  void string(const char* key) const {
    if (!at(key).is_string()) fail(name(key), "expected a string, got " + shown(at(key)));
  }
  void boolean(const char* key) const {
    if (!at(key).is_boolean()) fail(name(key), "expected true or false, got " + shown(at(key)));
  }
  // An integer in [lo, hi]: not 0.5, not 2^70 (a JSON number beyond 64 bits is a double).
  void integer(const char* key, int64_t lo, uint64_t hi) const {
    const json& v = at(key);
    bool ok = false;
    if (v.is_number_unsigned()) {  // nlohmann's type of every non-negative integer
      const auto u = v.get<uint64_t>();
      ok = u <= hi && (lo <= 0 || u >= static_cast<uint64_t>(lo));
    } else if (v.is_number_integer()) {
      const auto i = v.get<int64_t>();
      ok = i >= lo && (i < 0 || static_cast<uint64_t>(i) <= hi);
    }
    if (!ok) {
      fail(name(key), "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                          "], got " + shown(v));
    }
  }
  // A finite JSON number of seconds in [0, 1e9] (31 years: any real wall time or timeout).
  void seconds(const char* key) const {
    const json& v = at(key);
    if (!v.is_number() || !(v.get<double>() >= 0.0 && v.get<double>() <= 1e9))
      fail(name(key), "expected a number of seconds in [0, 1e9], got " + shown(v));
  }
  // A finite C99 hex float string ("0x1.8p+1") in [lo, hi], or null where `nullable`.
  void hex(const char* key, double lo, double hi, bool nullable) const {
    hex_value(at(key), name(key), lo, hi, nullable);
  }
  void hex_value(const json& v, const std::string& what, double lo, double hi,
                 bool nullable) const {
    if (nullable && v.is_null()) return;
    const char* expected =
        nullable ? "a finite hex float string or null (no data)" : "a finite hex float string";
    if (!v.is_string()) fail(what, std::string("expected ") + expected + ", got " + shown(v));
    const std::string& s = v.get_ref<const std::string&>();
    char* end = nullptr;
    const double d = s.empty() ? 0.0 : std::strtod(s.c_str(), &end);
    if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(d)) {
      fail(what, std::string("expected ") + expected + ", got " + shown(v));
    }
    if (d < lo || d > hi) {
      char buf[96];
      std::snprintf(buf, sizeof buf, " (%g) is %s %g", d, d < lo ? "below" : "above",
                    d < lo ? lo : hi);
      fail(what, "the value " + s + buf);
    }
  }

  std::string name(const char* key) const { return where_.empty() ? key : where_ + "." + key; }
  [[noreturn]] void fail(const std::string& what, const std::string& why) const {
    throw std::invalid_argument(file_ + ": " + what + ": " + why);
  }

 private:
  static std::string shown(const json& v) {
    std::string s = v.dump(-1, ' ', true, json::error_handler_t::replace);
    return s.size() > 60 ? s.substr(0, 57) + "..." : s;
  }
  const json& j_;
  std::string where_;
  const std::string& file_;
};

constexpr double kHuge = std::numeric_limits<double>::max();

void check_metrics(const json& x, const std::string& where, const std::string& file) {
  const Fields f(x, where, file);
  for (const auto& md : kRunMetricFields) {
    const std::string key(md.name);
    f.hex(key.c_str(), 0.0, kHuge, true);
  }
  const json& sat = f.at("saturation_fraction");
  if (!sat.is_array() || sat.size() > 64) {
    f.fail(f.name("saturation_fraction"), "expected an array of at most 64 fractions");
  }
  for (size_t i = 0; i < sat.size(); ++i) {
    f.hex_value(sat[i], f.name("saturation_fraction") + "[" + std::to_string(i) + "]", 0.0, 1.0,
                true);
  }
  f.integer("collisions", 0, std::numeric_limits<int>::max());
  f.boolean("completed");
}

void check_run(const json& r, const std::string& where, const std::string& file, uint64_t planned) {
  const Fields f(r, where, file);
  f.integer("index", 0, planned > 0 ? planned - 1 : 0);
  if (planned == 0) f.fail(f.name("index"), "a run in a plan of 0 runs");
  for (const char* k : {"case", "controller", "run_dir", "plugin", "scenario", "reason"})
    f.string(k);
  f.integer("repetition", 0, std::numeric_limits<int>::max());
  f.integer("seed", 0, std::numeric_limits<uint64_t>::max());
  f.hex("sim_time_s", 0.0, kHuge, false);
  f.hex("wall_time_s", 0.0, kHuge, false);
  f.boolean("completed");
  f.boolean("failed");
  check_metrics(f.at("metrics"), f.name("metrics"), file);
}

}  // namespace

void check_shard_manifest(const json& m, const std::string& file, size_t max_runs) {
  const Fields f(m, "", file);
  f.string("format");
  if (f.at("format").get_ref<const std::string&>() != "usvsim-bench-shard/3") {
    f.fail("format", "not a usvsim-bench-shard/3 manifest (got " + f.at("format").dump() + ")");
  }
  for (const char* k : {"usvsim_version", "suite_identity", "suite_name", "suite_file",
                        "suite_file_absolute", "filter"})
    f.string(k);
  f.integer("shards", 1, 999999);
  f.integer("shard", 1, f.at("shards").get<uint64_t>());
  f.integer("planned_runs", 0, max_runs);
  f.integer("repeats", 1, max_runs);
  if (!f.at("duration").is_null()) f.hex("duration", 0.0, kHuge, false);
  f.boolean("keep_telemetry");
  f.seconds("timeout_s");
  f.boolean("complete");
  f.seconds("wall_time_s");
  const json& runs = f.at("runs");
  if (!runs.is_array()) f.fail("runs", "expected an array");
  const auto planned = f.at("planned_runs").get<uint64_t>();
  if (runs.size() > planned) {
    f.fail("runs", std::to_string(runs.size()) + " runs in a plan of " + std::to_string(planned));
  }
  for (size_t i = 0; i < runs.size(); ++i)
    check_run(runs[i], "runs[" + std::to_string(i) + "]", file, planned);
}

}  // namespace usvsim
