// Wind: mean speed and direction with seeded gusts, and the wind force and moment on a vessel's
// above-water structure (DESIGN.md §4.6).
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "usvsim/hydro/fields.hpp"
#include "usvsim/hydro/rng.hpp"

namespace usvsim::hydro {

struct WindSpec {
  double speed = 0.0;          // m/s (>= 0), mean wind speed at the vessel's superstructure
  double from_deg = 0.0;       // deg clockwise from north, [0, 360): where the wind comes FROM
  double gust_sigma = 0.0;     // m/s (>= 0), standard deviation of the gust speed
  double gust_tau = 10.0;      // s (> 0), gust correlation time (first-order Gauss–Markov)
  double air_density = 1.225;  // kg/m^3 (> 0), ISA sea level
};

// The fields of environment.wind in a scenario; air_density is environment.air_density.
inline constexpr auto kWindSpecFields = make_fields<WindSpec>(
    "WindSpec",
    Field<WindSpec, double>{"speed", &WindSpec::speed, "m/s", Bounds::closed(0.0, 40.0),
                            "mean wind speed at 10 m"},
    Field<WindSpec, double>{"from_deg", &WindSpec::from_deg, "deg", Bounds::direction(),
                            "direction the wind comes from, clockwise from north"},
    Field<WindSpec, double>{"gust_sigma", &WindSpec::gust_sigma, "m/s", Bounds::closed(0.0, 20.0),
                            "standard deviation of the gust speed"},
    Field<WindSpec, double>{"gust_tau", &WindSpec::gust_tau, "s", Bounds::positive(),
                            "correlation time of the first-order Gauss–Markov gusts"});

// Throws std::invalid_argument naming the field ("WindSpec.gust_tau = 0: ...") for a value
// outside kWindSpecFields or air_density <= 0.
void validate(const WindSpec& spec);

// Mean wind plus a gust speed b(t) along the mean direction, b a first-order Gauss–Markov
// process db/dt = -b/tau + w(t) with stationary standard deviation gust_sigma, discretised
// exactly (e.g. Maybeck 1979, "Stochastic models, estimation and control" vol. 1, ch. 4; Fossen
// 2021 §10.1 models gusts likewise):
//   b_{k+1} = phi b_k + gust_sigma sqrt(1 - phi^2) n_k,  phi = exp(-dt/tau),  n_k ~ N(0, 1),
// so the statistics do not depend on dt. b_0 is drawn from the stationary distribution
// N(0, gust_sigma^2). The speed is max(0, speed + b): a lull never reverses the wind.
class WindModel {
 public:
  WindModel() : WindModel(WindSpec{}, 0) {}                    // calm
  WindModel(const WindSpec& spec, uint64_t gust_stream_seed);  // validates; pass
                                                               // stream_seed(seed, "gusts")
  // Advances the gust process by dt > 0 seconds (std::invalid_argument otherwise).
  void step(double dt);

  // Air velocity in NED (where the air moves TO): wind from the north gives (-U, 0, 0).
  Eigen::Vector3d velocity_N() const;
  Eigen::Vector3d mean_velocity_N() const { return speed_dir_N_ * spec_.speed; }
  double gust() const { return gust_; }  // m/s, current gust b
  double speed() const;                  // m/s, max(0, speed + b)
  const WindSpec& spec() const { return spec_; }

 private:
  WindSpec spec_;
  Rng rng_;
  Eigen::Vector3d speed_dir_N_ = Eigen::Vector3d::Zero();  // unit vector the wind blows towards
  double gust_ = 0.0;
};

// Projected above-water areas and wind coefficients of a vessel (the vessel asset's numbers).
// Typical coefficients (Fossen 2021 §10.1): cx 0.50–0.90, cy 0.70–0.95, cn 0.05–0.20.
struct WindageParams {
  double frontal_area = 0.0;  // m^2, A_Fw: projected area seen from ahead
  double lateral_area = 0.0;  // m^2, A_Lw: projected area seen from the side
  double length_oa = 0.0;     // m, L_oa
  double cx = 0.0;            // surge coefficient
  double cy = 0.0;            // sway coefficient
  double cn = 0.0;            // yaw coefficient (> 0: pressure centre forward of midship for
                              // bow winds, aft for stern winds)
  double z_centroid_B = 0.0;  // m, FRD z of the lateral area's centroid (negative = above the
                              // reference point); lever arm of the roll and pitch moments
};

// The fields of a vessel asset's `windage` (length_oa is the asset's own length_oa).
inline constexpr auto kWindageFields = make_fields<WindageParams>(
    "WindageParams",
    Field<WindageParams, double>{"frontal_area", &WindageParams::frontal_area, "m^2",
                                 Bounds::non_negative(),
                                 "projected above-water area seen from ahead"},
    Field<WindageParams, double>{"lateral_area", &WindageParams::lateral_area, "m^2",
                                 Bounds::non_negative(),
                                 "projected above-water area seen from the side"},
    Field<WindageParams, double>{"cx", &WindageParams::cx, "", Bounds::closed(0.0, 2.0),
                                 "surge wind coefficient (Fossen 2021 §10.1)"},
    Field<WindageParams, double>{"cy", &WindageParams::cy, "", Bounds::closed(0.0, 2.0),
                                 "sway wind coefficient"},
    Field<WindageParams, double>{"cn", &WindageParams::cn, "", Bounds::closed(-1.0, 1.0),
                                 "yaw wind coefficient"},
    Field<WindageParams, double>{
        "z_centroid", &WindageParams::z_centroid_B, "m", Bounds::any(),
        "z (B, down) of the lateral area's centroid; negative = above the reference point"});

// Throws std::invalid_argument naming the field ("WindageParams.frontal_area = -1: ...") for a
// value outside kWindageFields or a negative length_oa.
void validate(const WindageParams& p);

// Wind force and moment on the vessel, in body FRD about the body reference point:
// (X, Y, Z, K, M, N) with Z = 0. v_rel_air_B is the air's velocity relative to the vessel,
// expressed in B: R_NB^T wind.velocity_N() - v_NB_B (only its horizontal part is used).
// Fossen (2021, Handbook of Marine Craft Hydrodynamics and Motion Control, 2nd ed., §10.1),
// with (u_rw, v_rw) = -v_rel_air_B the vessel's velocity relative to the air, the angle of
// attack gamma_rw = -atan2(v_rw, u_rw) (0 for a wind from dead ahead, +90° for a wind from
// port, -90° from starboard) and q = rho_air V_rw^2 / 2:
//   X = -q cx cos(gamma_rw) A_Fw        wind from the bow pushes aft
//   Y =  q cy sin(gamma_rw) A_Lw        beam wind from port pushes to starboard (downwind)
//   N =  q cn sin(2 gamma_rw) A_Lw L_oa bow-quartering wind turns the bow downwind (away from
//                                       the wind), stern-quartering wind the stern
//   K = -z_centroid_B Y, M = z_centroid_B X  (the force acting at the lateral area's centroid:
//                                       a beam wind heels the vessel to leeward, a head wind
//                                       pitches the bow up)
Eigen::Matrix<double, 6, 1> wind_wrench_B(const WindageParams& p, double air_density,
                                          const Eigen::Vector3d& v_rel_air_B);

}  // namespace usvsim::hydro
