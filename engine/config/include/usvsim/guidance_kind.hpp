// The guidance-law choice (scenario key guidance.law) as an enum and its scenario spelling.
// Header-only so that the config layer (scenario.hpp) can hold the choice without depending
// on the planning layer that implements the laws (guidance.hpp).
#pragma once

#include <string_view>

namespace usvsim {

enum class GuidanceLawKind { l1, pursuit };

// "l1" / "pursuit": the scenario spelling.
[[nodiscard]] constexpr std::string_view to_string(GuidanceLawKind law) {
  switch (law) {
    case GuidanceLawKind::l1:
      return "l1";
    case GuidanceLawKind::pursuit:
      return "pursuit";
  }
  return "?";
}

}  // namespace usvsim
