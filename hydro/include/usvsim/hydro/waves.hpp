// Irregular waves: spectra, their discretisation into Airy components, and the wave field that
// both the hull strips and the renderer sample (DESIGN.md §4.6).
//
// Conventions
//   - Positions are horizontal NED coordinates (x_N north, y_N east), metres; time in seconds.
//   - A component travels in direction theta (radians, clockwise from north, the direction it
//     goes TO) with wave vector k (cos theta, sin theta) and elevation
//       eta = a cos(psi),  psi = k (x cos theta + y sin theta) - omega t + phi.
//     eta is positive UP: the free surface is at z_N = -eta.
//   - Deep water (Airy / linear theory, e.g. Newman 1977 "Marine Hydrodynamics" §6; DNV-RP-C205
//     (2021) §3.2): k = omega^2 / g; at depth d below the mean surface the particle velocity is
//       horizontal  a omega e^{-k d} cos(psi) (cos theta, sin theta)   (along the travel direction)
//       down (NED)  -a omega e^{-k d} sin(psi)
//     and the acceleration is its local time derivative,
//       horizontal  a omega^2 e^{-k d} sin(psi) (cos theta, sin theta),  down  a omega^2 e^{-k d}
//       cos(psi).
//   - Directions in specs are where waves come FROM (mariners' convention, degrees clockwise
//     from north): waves "from north" (from_deg = 0) travel south, towards -x_N.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "usvsim/hydro/fields.hpp"

namespace usvsim::hydro {

enum class SpectrumKind { None, PiersonMoskowitz, Jonswap };
inline constexpr EnumName<SpectrumKind> kSpectrumNames[] = {
    {SpectrumKind::None, "none"},
    {SpectrumKind::PiersonMoskowitz, "pierson-moskowitz"},
    {SpectrumKind::Jonswap, "jonswap"}};
constexpr std::span<const EnumName<SpectrumKind>> enum_names(SpectrumKind) {
  return kSpectrumNames;
}

// Limits of a sea this model accepts, defined once here: validate() enforces them and the
// scenario loader (engine/config/src/scenario.cpp) reads its keys against the same numbers.
//   Hs <= 20 m whatever the input form (hs, a Douglas sea state, the Pierson–Moskowitz wind
//   form): above the largest seas measured (about 19 m, WMO 2016's record buoy Hs of 19.0 m),
//   and far outside what a small USV model means.
//   Hs / lambda_p < 1/7 with the deep-water peak wavelength lambda_p = g Tp^2 / (2 pi): the
//   Stokes/Michell limiting steepness H/lambda = 1/7 of a regular wave (Michell 1893: 0.142);
//   a sea with Hs at that steepness would break everywhere, far outside linear (Airy) theory.
//   Spreading exponent and component count: the discretisation's working range (s = 100 is
//   already a spread of about 8 deg; 4096 components cost 64 times the default's step time).
inline constexpr double kMaxSignificantWaveHeight = 20.0;  // m
inline constexpr double kMaxWaveSteepness = 1.0 / 7.0;     // Hs / lambda_p, exclusive
inline constexpr double kMaxSpreadingExponent = 100.0;     // cos-2s exponent s
inline constexpr int kMaxWaveComponents = 4096;

struct WaveSpec {
  SpectrumKind kind = SpectrumKind::None;
  // m, significant wave height Hs = 4 sqrt(m0). 0 with wind_speed_19_5 > 0 selects the
  // Pierson–Moskowitz wind form; 0 with no wind means a calm sea (an empty field).
  double hs = 0.0;
  // s, peak period. 0 = derive from Hs with the Pierson–Moskowitz relation
  // wp = 0.40 sqrt(g / Hs) (DESIGN.md §4.6; Tp ≈ 5.0 sqrt(Hs)), for both spectra.
  // Must be 0 with the wind form (the wind speed fixes the peak).
  double tp = 0.0;
  double wind_speed_19_5 = 0.0;  // m/s, wind 19.5 m above the sea; PM wind form when hs == 0
  double gamma = 3.3;            // JONSWAP peak enhancement, 1 <= gamma <= 7
  double from_deg = 0.0;         // deg clockwise from north, [0, 360): mean direction FROM
  double spreading_s = 0.0;      // cos-2s spreading exponent, [0, kMaxSpreadingExponent]
  int n_components = 64;         // number of Airy components, [1, kMaxWaveComponents]
  double depth_ref = 0.1;        // m (>= 0) below the mean surface where kinematics are given
  double g = 9.80665;            // m/s^2, > 0
};

// The WaveSpec members by their scenario keys (environment.waves), with the bounds validate()
// checks. Hs, Tp and the wind speed are the resolved values here (0: absent or derived);
// the scenario's form of them (optional, with sea_state) is engine/config's WavesSpec.
inline constexpr auto kWaveSpecFields = make_fields<WaveSpec>(
    "WaveSpec",
    Field<WaveSpec, double>{"hs", &WaveSpec::hs, "m", Bounds::non_negative(),
                            "significant wave height"},
    Field<WaveSpec, double>{"tp", &WaveSpec::tp, "s", Bounds::non_negative(),
                            "peak period (0: derive from Hs)"},
    Field<WaveSpec, double>{"wind_speed", &WaveSpec::wind_speed_19_5, "m/s at 19.5 m",
                            Bounds::non_negative(),
                            "wind speed of the Pierson–Moskowitz wind form"},
    Field<WaveSpec, double>{"gamma", &WaveSpec::gamma, "-", Bounds::closed(1.0, 7.0),
                            "JONSWAP peak enhancement (an error with other spectra)"},
    Field<WaveSpec, double>{"from_deg", &WaveSpec::from_deg, "deg", Bounds::direction(),
                            "mean direction the waves come from"},
    Field<WaveSpec, double>{"spreading_s", &WaveSpec::spreading_s, "cos-2s exponent",
                            Bounds::closed(0.0, kMaxSpreadingExponent),
                            "directional spreading; 0 = long-crested"},
    Field<WaveSpec, int>{"components", &WaveSpec::n_components, "-",
                         Bounds::closed(1, kMaxWaveComponents), "number of wave components"});

// The scenario key of a WaveSpec member ("components" for n_components).
template <class M>
constexpr std::string_view wave_key(M WaveSpec::*member) {
  return field_of(kWaveSpecFields, member).key;
}

// Douglas sea state -> significant wave height at the top of its band (DESIGN.md §4.6):
// 0: 0, 1: 0.1, 2: 0.5, 3: 1.25, 4: 2.5, 5: 4, 6: 6 m. Throws std::out_of_range outside 0..6.
double douglas_sea_state_hs(int sea_state);

// Throws std::invalid_argument naming the offending field ("WaveSpec.hs = -1: ...") when the
// spec is not usable. Called by spectrum_density and WaveField::build.
void validate(const WaveSpec& spec);

// A limit a WaveSpec breaks: which field, by its scenario key (`hs`, `tp`, `wind_speed`:
// kWaveSpecFields), and why, with the numbers.
struct SeaLimitViolation {
  std::string field;
  std::string message;
};
// The physical limits above that depend on the input form (Hs after resolving it, the
// steepness) for a spec whose fields are otherwise valid; nullopt when it is within them.
// The spreading and component limits are kWaveSpecFields' bounds.
std::optional<SeaLimitViolation> check_sea_limits(const WaveSpec& spec);

// The sea state a spec resolves to: which form is used and its Hs and peak frequency.
struct ResolvedSea {
  SpectrumKind kind = SpectrumKind::None;  // None for a calm sea (Hs = 0 and no wind)
  bool wind_form = false;                  // PM from U19.5
  double hs = 0.0;                         // m
  double omega_peak = 0.0;                 // rad/s (0 when calm)
};
ResolvedSea resolve(const WaveSpec& spec);  // validates first

// One-sided spectral density S(omega) in m^2 s/rad, 0 for omega <= 0 or a calm sea.
//   PM, Hs form (Pierson & Moskowitz 1964, in the Hs/wp form of DNV-RP-C205 (2021) §3.5.5):
//     S = 5/16 Hs^2 wp^4 omega^-5 exp(-5/4 (wp/omega)^4)          (integrates to Hs^2/16 exactly)
//   PM, wind form (Pierson & Moskowitz 1964; Fossen 2021, Handbook of Marine Craft Hydrodynamics
//   and Motion Control, 2nd ed., §10.2):
//     S = alpha g^2 omega^-5 exp(-beta (g / (U19.5 omega))^4),  alpha = 8.1e-3, beta = 0.74,
//     i.e. the Hs form with Hs = 2 sqrt(alpha/beta) U^2/g ≈ 0.209 U^2/g, wp = (4 beta/5)^(1/4) g/U.
//   JONSWAP (Hasselmann et al. 1973, normalised as DNV-RP-C205 (2021) §3.5.5):
//     S = A_gamma S_PM(omega) gamma^exp(-(omega - wp)^2 / (2 sigma^2 wp^2)),
//     sigma = 0.07 (omega <= wp) / 0.09 (omega > wp), A_gamma = 1 - 0.287 ln(gamma).
//     A_gamma is DNV's fit: the integral is Hs^2/16 within +0.25 % at gamma = 3.3, -1.8 % at 7.
double spectrum_density(const WaveSpec& spec, double omega);

// Water surface and kinematics at one horizontal point (linear deep-water theory).
struct WaveSample {
  double eta = 0.0;      // m, surface elevation, positive UP (z_N = -eta)
  double deta_dx = 0.0;  // surface slope d(eta)/d(x_N) (north)
  double deta_dy = 0.0;  // surface slope d(eta)/d(y_N) (east)
  Eigen::Vector3d vel_N = Eigen::Vector3d::Zero();  // m/s, particle velocity at depth_ref, NED
  Eigen::Vector3d acc_N = Eigen::Vector3d::Zero();  // m/s^2, particle acceleration there, NED
  // Rate of change of the horizontal (north, east) velocity with depth d below the mean
  // surface at depth_ref (each component decays as e^{-k d}: d/dd = -k per component), for the
  // velocity at a point a little above or below depth_ref (1/s).
  Eigen::Vector2d dvel_dd_N = Eigen::Vector2d::Zero();
};

// One Airy component, as built (or as given to from_components).
struct WaveComponent {
  double amplitude = 0.0;  // m
  double omega = 0.0;      // rad/s
  double k = 0.0;          // rad/m (deep water: omega^2/g; ignored by from_components)
  double direction = 0.0;  // rad, travel direction (TO), clockwise from north
  double phase = 0.0;      // rad
};

class WaveField {
 public:
  WaveField() = default;  // no waves: every sample is zero

  // Discretises the spectrum of `spec` into spec.n_components Airy components drawn from
  // Rng streams derived from `wave_stream_seed` (pass stream_seed(scenario_seed, "waves")):
  //   - Frequency range [w_lo, w_hi] from energy cut-offs: 1e-5 of the continuous m0 below w_lo
  //     and 0.3 % above w_hi (for PM that is w_lo ≈ 0.57 wp, w_hi ≈ 4.5 wp).
  //   - N bins of equal width in ln(omega) (constant relative resolution, 3.3 % at N = 64: finer
  //     at the peak than equal widths in omega, coarser in the tail); each component's
  //     frequency uniformly jittered inside its bin, so the record has no 2 pi / d_omega repeat.
  //   - Amplitude a = sqrt(2 E_bin), E_bin = the integral of S over the bin (Gauss–Legendre),
  //     the exact form of sqrt(2 S(w) dw). No rescaling: the sampled m0 = sum a^2/2 is the
  //     spectrum's integral over [w_lo, w_hi] (within 0.3 % of Hs^2/16 for PM, and within the
  //     A_gamma accuracy for JONSWAP).
  //   - Phases uniform in [0, 2 pi); directions from the cos-2s spreading function
  //     D(theta) ∝ cos^{2s}((theta - theta0)/2) about theta0 = from_deg + 180° (Longuet-Higgins
  //     et al. 1963; Mitsuyasu et al. 1975), by rejection sampling; s = 0 means all theta0.
  //   Frequencies, phases and directions come from three separate sub-streams
  //   (stream_seed(seed, "frequency"/"phase"/"direction")), so changing the spreading does not
  //   change the frequencies or phases.
  // Throws std::invalid_argument (naming the field) on a bad spec.
  static WaveField build(const WaveSpec& spec, uint64_t wave_stream_seed);

  // A field made of given components (regular waves, tests). k is recomputed as omega^2/g.
  // Throws std::invalid_argument on negative amplitude/omega, non-finite values, bad depth/g.
  static WaveField from_components(std::span<const WaveComponent> components,
                                   double depth_ref = 0.1, double g = 9.80665);

  size_t size() const { return n_; }  // number of components
  bool empty() const { return n_ == 0; }
  double m0() const;                               // m^2, sum a_i^2 / 2 (the sampled variance)
  double hs_target() const { return hs_target_; }  // m, the resolved Hs (0 when calm)
  double tp_target() const { return tp_target_; }  // s, the resolved Tp (0 when calm)
  double depth_ref() const { return depth_ref_; }
  double gravity() const { return g_; }
  WaveComponent component(size_t i) const;  // i < size(), else std::out_of_range

  // Everything at one point, in double: one sin/cos per component gives all outputs (a
  // branch-free sincos that vectorises, accurate to a few 1e-16). The reference for the
  // float line/grid paths.
  WaveSample sample(double x_N, double y_N, double t) const;
  double elevation(double x_N, double y_N, double t) const;

  // n points evenly spaced along a line, (x0 + i dx, y0 + i dy) for i = 0..n-1 -> out[i].
  // The hot path (a vessel's hull strips every step; the renderer's rows). Per component: the
  // phase at the first point of every 64 and the phase step k.(dx, dy) are formed and reduced
  // to [-pi, pi] in double, their sin/cos evaluated in float; the other points follow by the
  // exact angle-addition recurrence psi_{i+1} = psi_i + k.d (a rotation by (cos, sin) of the
  // step), and the sums run in float on SoA arrays (4 lanes per SSE register). Agrees with
  // sample() (double throughout) to ~1e-6 relative: about 1e-6 m in elevation at Hs = 2.5 m
  // (tests/unit/hydro_waves.cpp states the bound). Two sin/cos per component per line of up to
  // 64 points instead of one per point: ~2 us for 32 points x 64 components on a 2.1 GHz
  // core (tools/bench/waves.cpp), against 4.7 us for the same recurrence in double and
  // 22-25 us for 32 calls of sample().
  // No allocation, no mutable state: safe to call from several threads.
  void sample_line(double x0, double y0, double dx, double dy, size_t n, double t,
                   WaveSample* out) const;

  // Elevation only on a regular grid, row-major: out[j * nx + i] = eta(x0 + i dx, y0 + j dy, t)
  // (rows run along x_N), as float for the renderer. Same float recurrence along each row.
  void elevation_grid(double x0, double y0, double dx, double dy, size_t nx, size_t ny, double t,
                      float* out) const;

 private:
  friend struct WaveFieldAccess;      // the evaluation kernels in waves.cpp
  void push(const WaveComponent& c);  // appends one component (k from omega)
  void finish();                      // pads the SoA arrays to a multiple of the lane count

  size_t n_ = 0;  // real components; the arrays below hold n_padded() entries (zeros after n_)
  double hs_target_ = 0.0;
  double tp_target_ = 0.0;
  double depth_ref_ = 0.1;
  double g_ = 9.80665;
  // Per-component constants, structure of arrays (see the conventions above; e = e^{-k d_ref}).
  std::vector<double> amp_, omega_, k_, dir_, phase_;  // as given (component access)
  std::vector<double> kx_, ky_;                        // k cos(theta), k sin(theta)
  std::vector<double> akx_, aky_;                      // a kx, a ky (slopes)
  std::vector<double> vx_, vy_, vz_;                   // a w e cos(theta), a w e sin(theta), a w e
  std::vector<double> ax_, ay_, az_;                   // same with a w^2 e
  std::vector<double> kvx_, kvy_;                      // k vx, k vy (depth rates)
  std::vector<float> f32_;  // float copies of a, akx, aky, vx, vy, vz, ax, ay, az, kvx, kvy
                            // (hot paths)
};

}  // namespace usvsim::hydro
