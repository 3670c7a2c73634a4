// Field tables: each parameter struct declares its fields once, as plain constexpr data (the
// key a scenario file gives it, the member, the unit, the allowed interval, one line of doc).
// The default is the struct's own member initialiser, read from a value-initialised struct,
// so it is written nowhere else. From a table come the range checks of hydro's validate()
// (check_fields below), the YAML reading of engine/config (read_fields in yaml_reader.hpp) and
// the key tables of the scenario documentation (engine/config/include/usvsim/field_docs.hpp).
//
// Enums name their values once with an EnumName array, found by argument-dependent lookup as
// `enum_names(E{})`; the scenario spelling and the parse come from it.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>

namespace usvsim::hydro {

// An interval of allowed values; an infinite end is unbounded. NaN is never inside.
struct Bounds {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  static constexpr Bounds any() { return {}; }
  static constexpr Bounds closed(double lo, double hi) { return {lo, hi, false, false}; }
  // (lo, hi]
  static constexpr Bounds open_closed(double lo, double hi) { return {lo, hi, true, false}; }
  // [lo, hi)
  static constexpr Bounds closed_open(double lo, double hi) { return {lo, hi, false, true}; }
  static constexpr Bounds positive() {
    return {0.0, std::numeric_limits<double>::infinity(), true, false};
  }
  static constexpr Bounds non_negative() {
    return {0.0, std::numeric_limits<double>::infinity(), false, false};
  }
  // A compass direction in degrees, [0, 360).
  static constexpr Bounds direction() { return closed_open(0.0, 360.0); }

  [[nodiscard]] constexpr bool contains(double v) const {
    if (!(lo_open ? v > lo : v >= lo)) return false;
    return hi_open ? v < hi : v <= hi;
  }
};

// "a number in [0, 40] (m/s)", "a number > 0 (s)"; no parentheses for an empty unit.
std::string describe_bounds(const Bounds& b, std::string_view unit);
// "an integer in [1, 4096]"
std::string describe_integer_bounds(const Bounds& b);
// The interval alone for documentation: "[0, 40]", "> 0", "(0, 30]", "" when unbounded.
std::string bounds_text(const Bounds& b);

// One field of struct S with member type T (double, int, bool, an enum with enum_names,
// std::optional of a number: absent unless given, std::array<double, N>: a list of N).
template <class S, class T>
struct Field {
  std::string_view key;   // the scenario key (and the name in messages)
  T S::*member;           // where the value lives
  std::string_view unit;  // SI unit as messages and docs print it; "-" dimensionless
  Bounds bounds;          // allowed values (numbers); ignored for bool and enums
  std::string_view doc;   // one line: what it is
  bool required = false;  // the file must give it (numbers only); else the default applies
};

// A struct's fields, with the struct's name for hydro's messages ("WindSpec.gust_tau").
template <class S, class... T>
struct FieldTable {
  std::string_view name;
  std::tuple<Field<S, T>...> fields;
};

template <class S, class... T>
constexpr FieldTable<S, T...> make_fields(std::string_view name, Field<S, T>... fields) {
  return {name, std::tuple<Field<S, T>...>{fields...}};
}

// The row of `table` whose member is `member` (a compile error when there is none).
template <class S, class M, class... T>
constexpr const Field<S, M>& field_of(const FieldTable<S, T...>& table, M S::*member) {
  const Field<S, M>* found = nullptr;
  std::apply(
      [&](const auto&... f) {
        (
            [&](const auto& row) {
              if constexpr (std::is_same_v<std::remove_cvref_t<decltype(row)>, Field<S, M>>) {
                if (row.member == member) found = &row;
              }
            }(f),
            ...);
      },
      table.fields);
  return *found;
}

// A row of another struct's table for a member of S2 with the same meaning (same key, unit,
// bounds and doc): the scenario's form of a hydro spec shares the hydro rows.
template <class S2, class S, class M>
constexpr Field<S2, M> same_field(const Field<S, M>& row, M S2::*member) {
  return {row.key, member, row.unit, row.bounds, row.doc, row.required};
}

// One enum value and its spelling.
template <class E>
struct EnumName {
  E value;
  std::string_view name;
};

template <class E>
concept NamedEnum = std::is_enum_v<E> && requires(E e) {
  enum_names(e);
};

template <NamedEnum E>
constexpr std::string_view enum_name(E e) {
  for (const auto& n : enum_names(E{})) {
    if (n.value == e) return n.name;
  }
  return "?";
}

template <NamedEnum E>
constexpr std::optional<E> parse_enum_name(std::string_view s) {
  for (const auto& n : enum_names(E{})) {
    if (n.name == s) return n.value;
  }
  return std::nullopt;
}

// "none | pierson-moskowitz | jonswap"
template <NamedEnum E>
std::string enum_choices(std::string_view separator = " | ") {
  std::string out;
  for (const auto& n : enum_names(E{})) {
    if (!out.empty()) out += separator;
    out += n.name;
  }
  return out;
}

template <class T>
struct is_optional : std::false_type {};
template <class T>
struct is_optional<std::optional<T>> : std::true_type {};

template <class T>
struct is_std_array : std::false_type {};
template <class T, std::size_t N>
struct is_std_array<std::array<T, N>> : std::true_type {};

namespace detail {
// Throws std::invalid_argument "Struct.key = value: expected <what>".
[[noreturn]] void bad_field(std::string_view table, std::string_view key, double value,
                            const std::string& expected);

template <class T>
void check_value(std::string_view table, std::string_view key, const T& v, const Bounds& b,
                 std::string_view unit) {
  if constexpr (is_optional<T>::value) {
    if (v) check_value(table, key, *v, b, unit);
  } else if constexpr (is_std_array<T>::value) {
    for (const auto& e : v) check_value(table, key, e, b, unit);
  } else if constexpr (std::is_same_v<T, bool>) {
  } else if constexpr (std::is_enum_v<T>) {
    if (enum_name(v) == "?") {
      bad_field(table, key, static_cast<double>(v), "one of " + enum_choices<T>());
    }
  } else if constexpr (std::is_integral_v<T>) {
    if (!b.contains(static_cast<double>(v)))
      bad_field(table, key, static_cast<double>(v), describe_integer_bounds(b));
  } else {
    if (!std::isfinite(v) || !b.contains(v)) bad_field(table, key, v, describe_bounds(b, unit));
  }
}
}  // namespace detail

// Throws std::invalid_argument naming the struct and field ("WindSpec.gust_tau = 0: expected
// a number > 0 (s)") for the first value outside its table's bounds (non-finite numbers and
// unnamed enum values included).
template <class S, class... T>
void check_fields(const FieldTable<S, T...>& table, const S& s) {
  std::apply(
      [&](const auto&... f) {
        (detail::check_value(table.name, f.key, s.*(f.member), f.bounds, f.unit), ...);
      },
      table.fields);
}

}  // namespace usvsim::hydro
