// Documentation generated from the field tables: the key tables of scenarios/README.md and
// assets/vessels/README.md, one per section, between marker comments
//   <!-- fields: environment.wind -->
//   ...
//   <!-- /fields -->
// so that the text a reader sees is the table the loader reads. `usvsim schema --update FILE`
// rewrites the blocks; tests/unit/field_docs.cpp fails when the committed text differs.
#pragma once

#include <algorithm>
#include <array>
#include <charconv>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <vector>

#include "usvsim/hydro/fields.hpp"

namespace usvsim {

namespace field_docs_detail {

// The shortest text that reads back as `v` ("0.01", "9.80665", "1.19e-6", "1e5").
inline std::string number_text(double v) {
  std::array<char, 32> buf{};
  auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  if (ec != std::errc{}) return "?";
  std::string out(buf.data(), end);
  const std::size_t e = out.find('e');
  if (e == std::string::npos) return out;
  std::string exponent = out.substr(e + 1);
  const bool negative = exponent[0] == '-';
  if (exponent[0] == '+' || negative) exponent.erase(0, 1);
  exponent.erase(0, std::min(exponent.find_first_not_of('0'), exponent.size() - 1));
  return out.substr(0, e + 1) + (negative ? "-" : "") + exponent;
}

// Markdown of a unit: m^2/s -> m²/s, "-" or "" -> —.
std::string unit_text(std::string_view unit);
// A table cell: '|' escaped.
std::string cell(std::string_view text);

template <class T>
std::string default_text(const T& v) {
  if constexpr (hydro::is_optional<T>::value) {
    return "none";
  } else if constexpr (std::is_same_v<T, bool>) {
    return v ? "true" : "false";
  } else if constexpr (std::is_enum_v<T>) {
    return "`" + std::string(hydro::enum_name(v)) + "`";
  } else if constexpr (hydro::is_std_array<T>::value) {
    std::string out = "[";
    for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + number_text(v[i]);
    return out + "]";
  } else {
    return number_text(static_cast<double>(v));
  }
}

template <class T>
std::string unit_of(std::string_view unit) {
  if constexpr (std::is_same_v<T, bool>) {
    return "bool";
  } else if constexpr (hydro::is_std_array<T>::value) {
    return unit_text(unit) + ", list of " + std::to_string(std::tuple_size_v<T>);
  } else {
    return unit_text(unit);
  }
}

template <class T>
std::string range_of(const hydro::Bounds& b) {
  if constexpr (std::is_same_v<T, bool>) {
    return "";
  } else if constexpr (std::is_enum_v<T>) {
    std::string out;
    for (const auto& n : enum_names(T{}))
      out += (out.empty() ? "`" : " \\| `") + std::string(n.name) + "`";
    return out;
  } else if constexpr (std::is_integral_v<T> || std::is_same_v<T, std::optional<int>>) {
    return "integer " + hydro::bounds_text(b);
  } else {
    return hydro::bounds_text(b);
  }
}

}  // namespace field_docs_detail

// One markdown row: | `key` | unit | default | range | notes |; the default is the member's
// value in `defaults` (a value-initialised S), or "required".
template <class S, class T>
std::string markdown_row(const hydro::Field<S, T>& f, const S& defaults) {
  namespace d = field_docs_detail;
  const std::string value = f.required ? "required" : d::default_text(defaults.*(f.member));
  return "| `" + std::string(f.key) + "` | " + d::unit_of<T>(f.unit) + " | " + value + " | " +
         d::range_of<T>(f.bounds) + " | " + d::cell(f.doc) + " |\n";
}

// The rows of every field of `table`, in its order.
template <class S, class... T>
std::string markdown_rows(const hydro::FieldTable<S, T...>& table) {
  const S defaults{};
  std::string out;
  std::apply([&](const auto&... f) { ((out += markdown_row(f, defaults)), ...); }, table.fields);
  return out;
}

// The generated key table of a scenario section ("simulation", "environment.wind", ...) or a
// vessel asset's ("vessel.windage", ...), with its header; nullopt for a name without a table.
std::optional<std::string> scenario_field_table(std::string_view section);
// The sections that have a table, in the order of scenarios/README.md, then the vessel's.
std::vector<std::string> scenario_field_sections();
// `text` with the body of every <!-- fields: NAME --> block replaced by the generated table
// (an unknown NAME is left as it is and listed in `unknown`).
std::string update_field_blocks(std::string_view text, std::vector<std::string>* unknown = nullptr);

}  // namespace usvsim
