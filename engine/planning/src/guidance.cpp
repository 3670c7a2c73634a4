// Guidance laws (l1: Park, Deyst & How 2004/2007 with the PX4 period/damping rule; pursuit:
// the bearing-to-the-L1-point law); the laws and their conventions are
// written out in guidance.hpp.
#include "usvsim/guidance.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include "usvsim/hydro/units.hpp"

namespace usvsim {

namespace {

using usvsim::hydro::kPi;

void require(bool ok, const char* name, const char* form) {
  if (!ok) throw std::invalid_argument(std::string("guidance: ") + name + " must be " + form);
}

// The scenario keys' bounds (kGuidanceFields), then the members the scenario does not set.
void check(const GuidanceParams& p, double mission_speed) {
  const auto finite = [](double v) { return std::isfinite(v); };
  require(finite(mission_speed) && mission_speed > 0.0, "mission_speed", "> 0 m/s");
  hydro::check_fields(kGuidanceFields, p);
  require(finite(p.max_intercept_deg) && p.max_intercept_deg > 0.0 && p.max_intercept_deg <= 90.0,
          "max_intercept_deg", "in (0, 90] deg");
  require(finite(p.lookahead_time) && p.lookahead_time >= 0.0, "lookahead_time", ">= 0 s");
  require(finite(p.max_course_lead_deg) && p.max_course_lead_deg > 0.0 &&
              p.max_course_lead_deg <= 180.0,
          "max_course_lead_deg", "in (0, 180] deg");
  require(finite(p.min_course_speed) && p.min_course_speed >= 0.0, "min_course_speed", ">= 0 m/s");
  require(finite(p.tracker.window) && p.tracker.window > 0.0, "tracker.window", "> 0 m");
  require(finite(p.tracker.end_tolerance) && p.tracker.end_tolerance >= 0.0,
          "tracker.end_tolerance", ">= 0 m");
}

// What both laws share: the closest-point tracker, the course and drift estimate, the L1
// reference point and the corner speed. Fills everything in GuidanceOutput except psi_ref,
// a_lat_cmd and course_ref.
class LookAhead {
 public:
  LookAhead(const Path& path, double mission_speed, const GuidanceParams& params)
      : path_(&path),
        mission_speed_(mission_speed),
        params_(params),
        sin_max_intercept_(std::sin(params.max_intercept_deg * kPi / 180.0)),
        tracker_(path, params.tracker) {}

  void reset(GuidanceOutput& out) {
    tracker_.reset();
    drift_init_ = false;
    out = GuidanceOutput{};
    out.u_ref = mission_speed_;
    out.psi_ref = path_->start().psi;
    out.course_ref = out.psi_ref;
    out.track = tracker_.last();
  }

  // Returns whether the course over ground is defined (V >= min_course_speed) and gives the
  // bearing from the vessel to the reference point.
  bool update(const GuidanceInput& in, GuidanceOutput& out, double& bearing) {
    const TrackPoint& tp = tracker_.update(in.x_N, in.y_N);
    out.track = tp;

    const double V = std::hypot(in.v_N, in.v_E);
    const bool have_course = V >= params_.min_course_speed && V > 0.0;
    const double chi = have_course ? std::atan2(in.v_E, in.v_N) : in.psi;
    out.ground_speed = V;
    out.course = wrap_pi(chi);

    // Drift angle: first-order low-pass of beta_m = chi - psi (backward Euler, exact for a
    // constant input), frozen while the course is undefined.
    if (have_course) {
      const double beta_m = wrap_pi(chi - in.psi);
      if (!drift_init_) {
        out.drift = beta_m;
        drift_init_ = true;
      } else {
        const double k = in.dt / (params_.crab_filter_time + in.dt);
        out.drift = wrap_pi(out.drift + k * wrap_pi(beta_m - out.drift));
      }
    }

    // L1 distance, lengthened far from the path to cap the intercept angle.
    const double L1 = std::max(l1_distance(params_, V), std::abs(tp.xte) / sin_max_intercept_);
    out.l1_distance = L1;

    const Pose2N ref = reference_point(in, tp, L1, out);
    bearing = std::atan2(ref.y - in.y_N, ref.x - in.x_N);
    out.eta = wrap_pi(bearing - chi);

    // Surge-speed setpoint from the curvature ahead.
    const double ahead = std::max(L1, mission_speed_ * params_.lookahead_time);
    out.lookahead_curvature = path_->max_abs_curvature(tp.s, tp.s + ahead);
    out.u_ref = corner_speed(params_, mission_speed_, out.lookahead_curvature);
    out.lateral_offset_ref = 0.0;
    return have_course;
  }

  [[nodiscard]] const PathTracker& tracker() const { return tracker_; }
  [[nodiscard]] const GuidanceParams& params() const { return params_; }
  [[nodiscard]] double mission_speed() const { return mission_speed_; }

 private:
  // The tracker's rule for advancing (path.hpp): it follows the vessel onto a later segment j
  // only across the end normal of every segment from its current one, k, to j - 1. A point of
  // the path that fails this is one the vessel can be steered to without the tracker ever
  // getting there: a route that folds back, seen from far off.
  [[nodiscard]] bool reachable(const Pose2N& p, double s, std::size_t k) const {
    const auto& segs = path_->segments();
    if (segs.empty()) return true;
    const std::size_t j = s >= path_->length() ? segs.size() - 1 : path_->segment_index_at(s);
    for (std::size_t i = k; i < j; ++i) {
      const Pose2N& e = segs[i].end;
      if ((p.x - e.x) * std::cos(e.psi) + (p.y - e.y) * std::sin(e.psi) < 0.0) return false;
    }
    return true;
  }

  // Reference point: the first s ahead of the closest point with |P(s) - p| = L1 (march, then
  // bisect), among the points the tracker can reach (reachable(); guidance.hpp, "fold rule").
  // At the closest point the distance is |xte| < L1, so a crossing lies ahead; the straight
  // extension beyond the path end guarantees one. Where the route folds back inside the L1
  // circle, the search stops at the first point the tracker cannot reach instead, closer than
  // L1: the vessel is steered back to the route ahead of its progress, not onto a later leg.
  Pose2N reference_point(const GuidanceInput& in, const TrackPoint& tp, double L1,
                         GuidanceOutput& out) const {
    const double L1sq = L1 * L1;
    const auto stop = [&](double s) {
      const Pose2N p = path_->pose_at(s);
      const double dx = p.x - in.x_N;
      const double dy = p.y - in.y_N;
      return dx * dx + dy * dy >= L1sq || !reachable(p, s, tp.segment);
    };
    const double h = L1 / 4.0;
    double s_lo = tp.s;
    double s_hi = tp.s;
    bool bracketed = false;
    for (int i = 0; i < 64; ++i) {
      s_hi = s_lo + h;
      if (stop(s_hi)) {
        bracketed = true;
        break;
      }
      s_lo = s_hi;
    }
    if (bracketed) {
      for (int i = 0; i < 48 && s_hi - s_lo > 1e-7; ++i) {
        const double mid = 0.5 * (s_lo + s_hi);
        if (stop(mid)) {
          s_hi = mid;
        } else {
          s_lo = mid;
        }
      }
    }
    const Pose2N ref = path_->pose_at(s_hi);
    out.ref_point_N = {ref.x, ref.y};
    out.ref_s = s_hi;
    out.ref_held = !reachable(ref, s_hi, tp.segment);
    return ref;
  }

  const Path* path_;
  double mission_speed_;
  GuidanceParams params_;
  double sin_max_intercept_;
  PathTracker tracker_;
  bool drift_init_ = false;
};

// Park, Deyst & How's lateral acceleration with the PX4 gain K = 4 zeta^2 and the curvature
// feed-forward that keeps a circle the equilibrium for K != 2 (guidance.hpp), m/s^2.
double l1_lateral_accel(const GuidanceParams& p, const GuidanceOutput& out) {
  const double V = out.ground_speed;
  const double K = 4.0 * p.damping * p.damping;
  return K * V * V / out.l1_distance * std::sin(out.eta) +
         (1.0 - 0.5 * K) * V * V * out.track.curvature;
}

// A law built on LookAhead: the accessors, the output and the reset are shared; a law adds
// its own state (reset_law) and turns the look-ahead into psi_ref (update). A new law that
// steers by a reference point ahead derives from this.
class LookAheadLaw : public GuidanceLaw {
 public:
  LookAheadLaw(const Path& path, double mission_speed, const GuidanceParams& params)
      : look_(path, mission_speed, params) {}
  void reset() final {
    look_.reset(out_);
    reset_law();
  }
  [[nodiscard]] const GuidanceOutput& last() const final { return out_; }
  [[nodiscard]] const PathTracker& tracker() const final { return look_.tracker(); }
  [[nodiscard]] const GuidanceParams& params() const final { return look_.params(); }
  [[nodiscard]] double mission_speed() const final { return look_.mission_speed(); }

 protected:
  virtual void reset_law() {}
  LookAhead look_;
  GuidanceOutput out_;
};

class PursuitGuidance final : public LookAheadLaw {
 public:
  PursuitGuidance(const Path& path, double mission_speed, const GuidanceParams& params)
      : LookAheadLaw(path, mission_speed, params) {
    reset();
  }
  [[nodiscard]] GuidanceLawKind kind() const override { return GuidanceLawKind::pursuit; }
  [[nodiscard]] std::unique_ptr<GuidanceLaw> clone() const override {
    return std::make_unique<PursuitGuidance>(*this);
  }
  const GuidanceOutput& update(const GuidanceInput& in) override {
    double bearing = 0.0;
    const bool have_course = look_.update(in, out_, bearing);
    out_.a_lat_cmd = l1_lateral_accel(look_.params(), out_);  // reported, not used
    out_.course_ref = wrap_pi(bearing);
    // Crab on: steer the heading so that the course (heading + drift) points at P_ref.
    const bool crab = look_.params().crab_compensation && have_course;
    out_.psi_ref = wrap_pi(bearing - (crab ? out_.drift : 0.0));
    return out_;
  }
};

class L1Guidance final : public LookAheadLaw {
 public:
  L1Guidance(const Path& path, double mission_speed, const GuidanceParams& params)
      : LookAheadLaw(path, mission_speed, params),
        max_lead_(params.max_course_lead_deg * kPi / 180.0) {
    reset();
  }
  [[nodiscard]] GuidanceLawKind kind() const override { return GuidanceLawKind::l1; }
  [[nodiscard]] std::unique_ptr<GuidanceLaw> clone() const override {
    return std::make_unique<L1Guidance>(*this);
  }
  const GuidanceOutput& update(const GuidanceInput& in) override {
    const GuidanceParams& p = look_.params();
    double bearing = 0.0;
    const bool have_course = look_.update(in, out_, bearing);
    if (!have_course) {
      // The course of a (nearly) stopped vessel is undefined: point the bow at P_ref and
      // hold the course state there, so that the law starts from it once under way.
      out_.a_lat_cmd = 0.0;
      course_rate_ = 0.0;
      out_.course_ref = wrap_pi(bearing);
      out_.psi_ref = out_.course_ref;
      course_init_ = true;
      return out_;
    }
    const double V = out_.ground_speed;
    const double chi_hat = in.psi + out_.drift;  // estimated course (filtered drift)
    double chi_d = out_.course_ref;
    if (!course_init_) {
      chi_d = out_.course;
      course_init_ = true;
    } else {
      chi_d += in.dt * course_rate_;  // forward Euler of chi_d' = a / V
    }
    // Anti-windup: the desired course stays within max_lead of the estimated course.
    const double lead = std::clamp(wrap_pi(chi_d - chi_hat), -max_lead_, max_lead_);
    out_.course_ref = wrap_pi(chi_hat + lead);

    out_.a_lat_cmd = l1_lateral_accel(p, out_);
    course_rate_ = out_.a_lat_cmd / V;
    const double beta = p.crab_compensation ? out_.drift : 0.0;
    out_.psi_ref = wrap_pi(out_.course_ref - beta + p.heading_lead_time * course_rate_);
    return out_;
  }

 private:
  void reset_law() override {
    course_rate_ = 0.0;
    course_init_ = false;
  }
  double max_lead_;
  double course_rate_ = 0.0;  // rad/s, a_cmd / V of the previous update
  bool course_init_ = false;
};

}  // namespace

double l1_distance(const GuidanceParams& params, double ground_speed) {
  // PX4 ECL L1: L1 = L1_ratio * V, L1_ratio = (1/pi) * damping * period.
  return std::max(params.min_l1, params.damping * params.period * ground_speed / kPi);
}

double corner_speed(const GuidanceParams& params, double mission_speed, double kappa_abs) {
  double u = mission_speed;
  // Steady turn: u^2 |kappa| = a_lat  =>  u = sqrt(a_lat / |kappa|).
  if (kappa_abs > 0.0) u = std::min(u, std::sqrt(params.corner_lateral_accel / kappa_abs));
  return std::max(u, params.min_speed_fraction * mission_speed);
}

std::unique_ptr<GuidanceLaw> make_guidance(const Path& path, double mission_speed,
                                           const GuidanceParams& params) {
  check(params, mission_speed);
  switch (params.law) {
    case GuidanceLawKind::l1:
      return std::make_unique<L1Guidance>(path, mission_speed, params);
    case GuidanceLawKind::pursuit:
      return std::make_unique<PursuitGuidance>(path, mission_speed, params);
  }
  throw std::invalid_argument("guidance: unknown law");
}

}  // namespace usvsim
