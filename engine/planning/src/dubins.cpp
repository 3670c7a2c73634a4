// Dubins paths (Dubins 1957) with the closed-form segment lengths of Shkel & Lumelsky (2001).
//
// The closed forms are written for the mathematical convention: counter-clockwise angles
// theta from the x axis, L = counter-clockwise. We map N (x north, y east, psi clockwise from
// north) onto it by x_m = east, y_m = north, theta = pi/2 - psi: then a physical left turn
// (psi decreasing, counter-clockwise seen from above) is theta increasing, the math L, and
// the word names carry over unchanged. Lengths are normalised by R (Shkel & Lumelsky,
// Section 2): the goal is moved to (d, 0), d = D/R, and the headings become
// alpha = theta0 - phi, beta = theta1 - phi, phi = the bearing of the goal.
#include "usvsim/dubins.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <stdexcept>
#include "usvsim/hydro/fields.hpp"
#include "usvsim/hydro/units.hpp"

namespace usvsim {

namespace {

using usvsim::hydro::kPi;

bool finite_pose(const Pose2N& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.psi);
}

// Normalised (R = 1) lengths (t, p, q) of one word, or false if it has no solution.
// sa = sin(alpha) etc.; cab = cos(alpha - beta).
struct Normalised {
  double a, b, d, sa, sb, ca, cb, cab;
};

bool word_lengths_raw(DubinsWord w, const Normalised& n, double out[3]) {
  const double a = n.a, b = n.b, d = n.d, sa = n.sa, sb = n.sb, ca = n.ca, cb = n.cb;
  const double cab = n.cab;
  switch (w) {
    case DubinsWord::LSL: {
      // Outer tangent of the two left circles: p^2 = |c1 - c0|^2.
      const double p2 = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sa - sb);
      if (p2 < -1e-12) return false;
      const double th = std::atan2(cb - ca, d + sa - sb);  // heading of the straight
      out[0] = wrap_2pi(th - a);
      out[1] = std::sqrt(std::max(p2, 0.0));
      out[2] = wrap_2pi(b - th);
      if (out[1] < 1e-9) {  // same circle: one arc; the bearing of a null vector is arbitrary
        out[0] = wrap_2pi(b - a);
        out[2] = 0.0;
      }
      return true;
    }
    case DubinsWord::RSR: {
      const double p2 = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sb - sa);
      if (p2 < -1e-12) return false;
      const double th = std::atan2(ca - cb, d - sa + sb);
      out[0] = wrap_2pi(a - th);
      out[1] = std::sqrt(std::max(p2, 0.0));
      out[2] = wrap_2pi(th - b);
      if (out[1] < 1e-9) {
        out[0] = wrap_2pi(a - b);
        out[2] = 0.0;
      }
      return true;
    }
    case DubinsWord::LSR: {
      // Inner tangent: p^2 = |c1 - c0|^2 - 4 (circles must not overlap).
      const double p2 = -2.0 + d * d + 2.0 * cab + 2.0 * d * (sa + sb);
      if (p2 < -1e-12) return false;
      const double p = std::sqrt(std::max(p2, 0.0));
      const double th = std::atan2(-ca - cb, d + sa + sb) - std::atan2(-2.0, p);
      out[0] = wrap_2pi(th - a);
      out[1] = p;
      out[2] = wrap_2pi(th - b);
      return true;
    }
    case DubinsWord::RSL: {
      const double p2 = -2.0 + d * d + 2.0 * cab - 2.0 * d * (sa + sb);
      if (p2 < -1e-12) return false;
      const double p = std::sqrt(std::max(p2, 0.0));
      const double th = std::atan2(ca + cb, d - sa - sb) - std::atan2(2.0, p);
      out[0] = wrap_2pi(a - th);
      out[1] = p;
      out[2] = wrap_2pi(b - th);
      return true;
    }
    case DubinsWord::RLR: {
      // Middle circle tangent to both: the triangle of centres has sides 2, 2, |c1 - c0|,
      // so the angle at the middle centre has cos = 1 - |c1 - c0|^2 / 8.
      const double c = (6.0 - d * d + 2.0 * cab + 2.0 * d * (sa - sb)) / 8.0;
      if (std::abs(c) > 1.0 + 1e-12) return false;
      const double p = wrap_2pi(2.0 * kPi - std::acos(std::clamp(c, -1.0, 1.0)));
      const double t = wrap_2pi(a - std::atan2(ca - cb, d - sa + sb) + p / 2.0);
      out[0] = t;
      out[1] = p;
      out[2] = wrap_2pi(a - b - t + p);
      return true;
    }
    case DubinsWord::LRL: {
      const double c = (6.0 - d * d + 2.0 * cab + 2.0 * d * (sb - sa)) / 8.0;
      if (std::abs(c) > 1.0 + 1e-12) return false;
      const double p = wrap_2pi(2.0 * kPi - std::acos(std::clamp(c, -1.0, 1.0)));
      const double t = wrap_2pi(-a - std::atan2(ca - cb, d + sa - sb) + p / 2.0);
      out[0] = t;
      out[1] = p;
      out[2] = wrap_2pi(b - a - t + p);
      return true;
    }
  }
  return false;
}

// An end arc that rounds to 2 pi - epsilon (1e-6 rad: tangent circles make the inner-tangent
// words lose half their digits in the square root) is a zero arc, the wrap of a tiny negative
// angle; a full turn is never the first or last piece of a Dubins word.
bool word_lengths(DubinsWord w, const Normalised& n, double out[3]) {
  if (!word_lengths_raw(w, n, out)) return false;
  for (int i : {0, 2}) {
    if (out[i] > 2.0 * kPi - 1e-6) out[i] = 0.0;
  }
  return true;
}

}  // namespace

namespace {
constexpr hydro::EnumName<DubinsWord> kDubinsWordNames[] = {
    {DubinsWord::LSL, "LSL"}, {DubinsWord::RSR, "RSR"}, {DubinsWord::LSR, "LSR"},
    {DubinsWord::RSL, "RSL"}, {DubinsWord::RLR, "RLR"}, {DubinsWord::LRL, "LRL"}};
}  // namespace

// Found by argument-dependent lookup (usvsim/hydro/fields.hpp).
constexpr std::span<const hydro::EnumName<DubinsWord>> enum_names(DubinsWord) {
  return kDubinsWordNames;
}

const char* dubins_word_name(DubinsWord word) {
  return hydro::enum_name(word).data();  // the table's names are string literals
}

Path DubinsPath::to_path() const {
  const char* name = dubins_word_name(word);
  Path path(start);
  for (int i = 0; i < 3; ++i) {
    const double len = lengths[static_cast<std::size_t>(i)];
    switch (name[i]) {
      case 'L':
        path.left(radius, len / radius);
        break;
      case 'R':
        path.right(radius, len / radius);
        break;
      default:
        path.line(len);
        break;
    }
  }
  return path;
}

std::optional<DubinsPath> dubins_path(const Pose2N& start, const Pose2N& goal, double radius,
                                      DubinsWord word) {
  if (!finite_pose(start) || !finite_pose(goal)) {
    throw std::invalid_argument("Dubins path: start and goal poses must be finite");
  }
  if (!std::isfinite(radius) || radius <= 0.0) {
    throw std::invalid_argument("Dubins path: turning radius must be finite and > 0 m");
  }
  // To the math frame (x_m east, y_m north, theta = pi/2 - psi), then normalise.
  const double dx = goal.y - start.y;
  const double dy = goal.x - start.x;
  const double d = std::hypot(dx, dy) / radius;
  const double phi = (d > 0.0) ? std::atan2(dy, dx) : 0.0;
  const double th0 = kPi / 2.0 - start.psi;
  const double th1 = kPi / 2.0 - goal.psi;
  Normalised n{};
  n.a = wrap_2pi(th0 - phi);
  n.b = wrap_2pi(th1 - phi);
  n.d = d;
  n.sa = std::sin(n.a);
  n.sb = std::sin(n.b);
  n.ca = std::cos(n.a);
  n.cb = std::cos(n.b);
  n.cab = std::cos(n.a - n.b);
  double l[3] = {0.0, 0.0, 0.0};
  if (!word_lengths(word, n, l)) return std::nullopt;
  DubinsPath out;
  out.start = start;
  out.goal = goal;
  out.radius = radius;
  out.word = word;
  out.lengths = {l[0] * radius, l[1] * radius, l[2] * radius};
  return out;
}

std::array<std::optional<DubinsPath>, 6> dubins_all(const Pose2N& start, const Pose2N& goal,
                                                    double radius) {
  std::array<std::optional<DubinsPath>, 6> out;
  for (std::size_t i = 0; i < kDubinsWords.size(); ++i) {
    out[i] = dubins_path(start, goal, radius, kDubinsWords[i]);
  }
  return out;
}

DubinsPath dubins_shortest(const Pose2N& start, const Pose2N& goal, double radius) {
  const auto all = dubins_all(start, goal, radius);
  std::optional<DubinsPath> best;
  for (const auto& p : all) {
    if (p && (!best || p->length() < best->length() - 1e-12)) best = p;
  }
  if (!best) throw std::logic_error("Dubins path: no word has a solution (cannot happen)");
  return *best;
}

}  // namespace usvsim
