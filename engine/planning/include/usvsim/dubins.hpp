// Dubins paths: the shortest curves of bounded curvature (radius R) between two planar
// poses for a vehicle that only moves forward (Dubins 1957). The optimum is one of six
// words of circular arcs (L = left, R = right) and straight lines (S): LSL, RSR, LSR, RSL,
// RLR, LRL. Segment lengths use the closed forms of Shkel & Lumelsky (2001, "Classification
// of the Dubins set", Robotics and Autonomous Systems 34, Table 1 / Section 2), the same as
// LaValle (2006, "Planning Algorithms", Section 15.3.1).
//
// Poses are in N (x north, y east, psi clockwise from north; see path.hpp). A LEFT turn is
// counter-clockwise seen from above (psi decreasing), a RIGHT turn clockwise (psi increasing).
#pragma once

#include <array>
#include <optional>
#include <string>

#include "usvsim/path.hpp"

namespace usvsim {

enum class DubinsWord { LSL, RSR, LSR, RSL, RLR, LRL };
inline constexpr std::array<DubinsWord, 6> kDubinsWords{DubinsWord::LSL, DubinsWord::RSR,
                                                        DubinsWord::LSR, DubinsWord::RSL,
                                                        DubinsWord::RLR, DubinsWord::LRL};
// "LSL", "RSR", ...
const char* dubins_word_name(DubinsWord word);

struct DubinsPath {
  Pose2N start;
  Pose2N goal;
  double radius = 0.0;  // m
  DubinsWord word = DubinsWord::LSL;
  std::array<double, 3> lengths{};  // m, arc length of each of the three pieces (>= 0)

  [[nodiscard]] double length() const { return lengths[0] + lengths[1] + lengths[2]; }
  // As a Path (pieces shorter than 1e-9 m are dropped). Its end equals `goal` to rounding.
  [[nodiscard]] Path to_path() const;
};

// The path of one word, or nullopt where that word has no solution for this pair of poses
// (LSR / RSL when the circles overlap, RLR / LRL when the circles are more than 4R apart).
// Throws std::invalid_argument for a non-finite pose or a radius that is not > 0.
[[nodiscard]] std::optional<DubinsPath> dubins_path(const Pose2N& start, const Pose2N& goal,
                                                    double radius, DubinsWord word);
// All six words in kDubinsWords order.
[[nodiscard]] std::array<std::optional<DubinsPath>, 6> dubins_all(const Pose2N& start,
                                                                  const Pose2N& goal,
                                                                  double radius);
// The shortest of the six (there is always at least one CSC solution). Ties go to the
// earlier word in kDubinsWords order.
[[nodiscard]] DubinsPath dubins_shortest(const Pose2N& start, const Pose2N& goal, double radius);

}  // namespace usvsim
