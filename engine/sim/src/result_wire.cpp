// RunResult over the isolation pipe (result_wire.hpp).
#include "result_wire.hpp"

#include <cstring>
#include <stdexcept>

#include "usvsim/outside_text.hpp"

namespace usvsim::result_wire {

namespace {

void put_raw(std::string& s, const void* p, size_t n) { s.append(static_cast<const char*>(p), n); }
template <class T>
void put(std::string& s, const T& v) {
  put_raw(s, &v, sizeof(v));
}

void put_str(std::string& s, const std::string& v) {
  put<uint64_t>(s, v.size());
  s += v;
}

struct Reader {
  const std::string& s;
  size_t pos = 0;
  void raw(void* p, size_t n) {
    if (pos + n > s.size()) throw std::runtime_error("truncated result");
    std::memcpy(p, s.data() + pos, n);
    pos += n;
  }
  template <class T>
  T get() {
    T v{};
    raw(&v, sizeof(v));
    return v;
  }
  std::string str() {
    const auto n = get<uint64_t>();
    if (n > s.size() - pos) throw std::runtime_error("truncated result");
    std::string v = s.substr(pos, n);
    pos += n;
    return v;
  }
};

constexpr uint64_t kMagic = 0x75737673696d5231ull;  // "usvsimR1"

}  // namespace

void put_u64(std::string& s, uint64_t v) { put(s, v); }

std::string encode(const RunResult& r) {
  std::string s;
  put(s, kMagic);
  put_str(s, r.scenario);
  put_str(s, r.controller);
  put(s, r.seed);
  put(s, r.sim_time_s);
  put(s, r.wall_time_s);
  put(s, r.real_time_factor);
  const RunMetrics& m = r.metrics;
  for (const auto& f : kRunMetricFields) put(s, m.*f.member);
  put<uint64_t>(s, m.saturation_fraction.size());
  for (double v : m.saturation_fraction) put(s, v);
  put(s, m.collisions);
  put<uint8_t>(s, m.completed ? 1 : 0);
  put<uint8_t>(s, r.completed ? 1 : 0);
  put<uint8_t>(s, r.failed ? 1 : 0);
  put_str(s, r.failure_reason);
  put(s, kMagic);
  return s;
}

RunResult decode(const std::string& s) {
  Reader rd{s};
  if (rd.get<uint64_t>() != kMagic) throw std::runtime_error("bad result header");
  RunResult r;
  r.scenario = rd.str();
  r.controller = rd.str();
  r.seed = rd.get<uint64_t>();
  r.sim_time_s = rd.get<double>();
  r.wall_time_s = rd.get<double>();
  r.real_time_factor = rd.get<double>();
  RunMetrics& m = r.metrics;
  for (const auto& f : kRunMetricFields) m.*f.member = rd.get<double>();
  const auto n = rd.get<uint64_t>();
  if (n > 64) throw std::runtime_error("bad result");
  m.saturation_fraction.resize(n);
  for (auto& v : m.saturation_fraction) v = rd.get<double>();
  m.collisions = rd.get<int>();
  m.completed = rd.get<uint8_t>() != 0;
  r.completed = rd.get<uint8_t>() != 0;
  r.failed = rd.get<uint8_t>() != 0;
  // Bytes from another process, which a plugin ran in: made one clean line again.
  r.failure_reason = clean_line(rd.str(), 1u << 16);
  if (rd.get<uint64_t>() != kMagic || rd.pos != s.size()) throw std::runtime_error("bad result");
  return r;
}

}  // namespace usvsim::result_wire
