// The scenario spelling of every enum of the configuration, from one {value, name} table per
// enum (hydro::EnumName, found by argument-dependent lookup as enum_names(E{})): to_string
// gives the name, hydro::parse_enum_name the value, MapReader::enum_choice reads a key with a
// positioned error that lists the allowed names.
#pragma once

#include <string_view>

#include "usvsim/hydro/fields.hpp"

namespace usvsim {

template <hydro::NamedEnum E>
[[nodiscard]] constexpr std::string_view to_string(E e) {
  return hydro::enum_name(e);
}

}  // namespace usvsim
