// Strict YAML reading with file:line:col diagnostics.
//
// Every loader (scenario, suite, vessel asset, map) reads through MapReader: it knows
// which keys it consumed, so an unknown (misspelt) key is an error; every accessor
// names the full key path and the expected form when the value is wrong. Errors are
// collected (not thrown one by one) so that `usvsim validate` can print them all.
#pragma once

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "usvsim/diagnostic.hpp"  // Diagnostic, ConfigError
#include "usvsim/enum_names.hpp"
#include "usvsim/hydro/fields.hpp"

namespace usvsim {

// One YAML file being read. Collects diagnostics for that file.
class YamlFile {
 public:
  // Reads and parses; a missing file or a syntax error becomes a diagnostic.
  explicit YamlFile(std::filesystem::path path);
  [[nodiscard]] bool ok() const { return parsed_; }
  [[nodiscard]] const YAML::Node& root() const { return root_; }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  [[nodiscard]] std::filesystem::path dir() const { return path_.parent_path(); }

  void error(const YAML::Mark& mark, std::string message);
  void error_at_top(std::string message);
  [[nodiscard]] bool has_errors() const { return !diags_.empty(); }
  [[nodiscard]] std::vector<Diagnostic>& diagnostics() { return diags_; }
  // Throws ConfigError if any diagnostic was recorded.
  void throw_if_errors() const;

 private:
  std::filesystem::path path_;
  YAML::Node root_;
  bool parsed_ = false;
  std::vector<Diagnostic> diags_;
};

// Numeric range with a human description of the unit, used in messages.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_inclusive = true;
  bool hi_inclusive = true;
  std::string_view unit = "";

  static Range any(std::string_view unit = "") { return Range{.unit = unit}; }
  static Range positive(std::string_view unit = "") {
    return Range{.lo = 0.0, .lo_inclusive = false, .unit = unit};
  }
  static Range non_negative(std::string_view unit = "") { return Range{.lo = 0.0, .unit = unit}; }
  static Range closed(double lo, double hi, std::string_view unit = "") {
    return Range{.lo = lo, .hi = hi, .unit = unit};
  }
  [[nodiscard]] bool contains(double v) const;
  [[nodiscard]] std::string describe() const;  // "a number > 0 (s)"
};

// A mapping node being read. Keys read through it are marked as known; finish()
// reports the rest as unknown keys.
class MapReader {
 public:
  // `node` must be a map (or null/undefined, which reads as an empty map when
  // `optional_section` is true). `key_path` is the dotted path used in messages.
  MapReader(YamlFile& file, const YAML::Node& node, std::string key_path,
            bool optional_section = true);

  [[nodiscard]] bool has(const std::string& key) const;
  [[nodiscard]] bool valid() const { return valid_; }
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] YamlFile& file() { return *file_; }
  [[nodiscard]] YAML::Mark mark() const;
  [[nodiscard]] YAML::Mark mark_of(const std::string& key) const;  // of the value
  [[nodiscard]] std::string key_path(const std::string& key) const;

  // Numbers. `required` records "missing required key" when absent.
  double number(const std::string& key, double default_value, const Range& range);
  std::optional<double> optional_number(const std::string& key, const Range& range);
  double required_number(const std::string& key, const Range& range);
  int64_t integer(const std::string& key, int64_t default_value, int64_t lo, int64_t hi);
  std::optional<int64_t> optional_integer(const std::string& key, int64_t lo, int64_t hi);
  uint64_t seed(const std::string& key, uint64_t default_value);
  bool boolean(const std::string& key, bool default_value);
  std::string string(const std::string& key, const std::string& default_value);
  std::string required_string(const std::string& key);
  // One of `choices`; the message lists them.
  std::string choice(const std::string& key, const std::string& default_value,
                     const std::vector<std::string>& choices);
  // One of `choices` (spelling, value) parsed into its value: a choice leaves the loader as an
  // enum, never as a string the run has to compare.
  template <class E>
  E choice_of(const std::string& key, E default_value,
              const std::vector<std::pair<std::string, E>>& choices) {
    std::vector<std::string> names;
    std::string default_name;
    for (const auto& [n, v] : choices) {
      names.push_back(n);
      if (v == default_value) default_name = n;
    }
    const std::string got = choice(key, default_name, names);
    for (const auto& [n, v] : choices) {
      if (n == got) return v;
    }
    return default_value;
  }
  // One of the names of E (its enum_names table); the message lists them.
  template <hydro::NamedEnum E>
  E enum_choice(const std::string& key, E default_value) {
    std::vector<std::string> names;
    for (const auto& n : enum_names(E{})) names.emplace_back(n.name);
    const std::string got = choice(key, std::string(hydro::enum_name(default_value)), names);
    return hydro::parse_enum_name<E>(got).value_or(default_value);
  }
  // Fixed-length numeric list, e.g. [x, y].
  std::vector<double> number_list(const std::string& key, size_t expected_len, const Range& range,
                                  bool required);
  // Path relative to the file's folder; must exist.
  std::optional<std::filesystem::path> file_path(const std::string& key, bool required);

  // Sub-sections.
  MapReader map(const std::string& key, bool required = false);
  // Raw access for lists and free-form maps; marks the key as known.
  YAML::Node raw(const std::string& key);

  // Reports keys that were never read. Call once at the end of the section.
  void finish();

  // Record an error on a key (or the section when key is empty).
  void error(const std::string& key, const std::string& message);

 private:
  YAML::Node lookup(const std::string& key);
  YamlFile* file_;
  YAML::Node node_;
  std::string path_;
  bool valid_ = true;
  std::set<std::string> consumed_;
  // Keys asked about with has() (sections read only when present): allowed keys too, named in
  // the "expected one of" list of an unknown-key error.
  mutable std::set<std::string> mentioned_;
};

// The Range (for messages) of a field table's bounds and unit.
Range to_range(const hydro::Bounds& b, std::string_view unit);

// Reads one field of a table into `out`; the value already there is the default (a base
// file's or the struct's own), a given value must lie in the field's bounds.
template <class S, class T>
void read_field(MapReader& m, const hydro::Field<S, T>& f, S& out) {
  const std::string key(f.key);
  T& v = out.*(f.member);
  if constexpr (std::is_same_v<T, bool>) {
    v = m.boolean(key, v);
  } else if constexpr (std::is_enum_v<T>) {
    v = m.enum_choice(key, v);
  } else if constexpr (std::is_same_v<T, std::optional<int>>) {
    if (auto x = m.optional_integer(key, static_cast<int64_t>(f.bounds.lo),
                                    static_cast<int64_t>(f.bounds.hi)))
      v = static_cast<int>(*x);
  } else if constexpr (std::is_same_v<T, std::optional<double>>) {
    if (auto x = m.optional_number(key, to_range(f.bounds, f.unit))) v = *x;
  } else if constexpr (hydro::is_std_array<T>::value) {
    if (m.has(key)) {
      auto x = m.number_list(key, v.size(), to_range(f.bounds, f.unit), false);
      if (x.size() == v.size()) std::copy(x.begin(), x.end(), v.begin());
    }
  } else if constexpr (std::is_integral_v<T>) {
    v = static_cast<T>(
        m.integer(key, v, static_cast<int64_t>(f.bounds.lo), static_cast<int64_t>(f.bounds.hi)));
  } else {
    static_assert(std::is_same_v<T, double>, "field type without a reader");
    v = f.required ? m.required_number(key, to_range(f.bounds, f.unit))
                   : m.number(key, v, to_range(f.bounds, f.unit));
  }
}

// Reads every field of `table` (in its order) into `out`. Does not call finish(): a section
// may have keys outside the table (sub-sections, lists).
template <class S, class... T>
void read_fields(MapReader& m, const hydro::FieldTable<S, T...>& table, S& out) {
  std::apply([&](const auto&... f) { (read_field(m, f, out), ...); }, table.fields);
}

// Why `s` cannot be a string value (file names, CSV fields, telemetry headers are made from
// them): a NUL or another control character, C0 (U+0000..U+001F but tab and line breaks, and
// U+007F) or C1 (U+0080..U+009F, NEL U+0085 among them), or bytes that are not valid UTF-8;
// nullopt when it is fine.
std::optional<std::string> string_value_problem(std::string_view s);

// Helper for numeric scalars outside maps (list entries).
std::optional<double> scalar_number(YamlFile& file, const YAML::Node& node, const std::string& what,
                                    const Range& range);

}  // namespace usvsim
