// usvsim verify SCENARIO [--out DIR]: the same thrust program through the 6-DOF simulation
// and the 3-DOF reference model; verify.json with the errors and `passed` (position RMS error
// <= 10 % of the distance travelled and heading RMS error <= 10 deg); exit status 1 if not.
#include <cstdio>
#include <memory>
#include <string>

#include "cli_checks.hpp"
#include "command_registry.hpp"
#include "usvsim/verify.hpp"

namespace {

usvsim::cli::CommandRegistrar reg{
    "verify", 30, [](CLI::App& app) -> usvsim::cli::RunFn {
      auto scenario = std::make_shared<std::string>();
      auto out = std::make_shared<std::string>("verify-out");
      auto* sub = app.add_subcommand(
          "verify",
          "Compare the 6-DOF simulation with the 3-DOF manoeuvring model on a thrust program");
      sub->add_option("SCENARIO", *scenario,
                      "open-loop scenario (thrust_program), e.g. scenarios/manoeuvres/zigzag.yaml")
          ->required();
      sub->add_option("--out,-o", *out, "output folder")->capture_default_str();
      return [scenario, out]() -> int {
        if (!usvsim::cli::check_not_empty("verify", "--out", *out)) return 2;
        std::shared_ptr<const usvsim::Model> model;
        try {
          model = usvsim::compile(usvsim::load_scenario(*scenario));
          const auto v = usvsim::verify(model, *out);
          if (v.run_failed) {
            std::fprintf(stderr, "%s: 6-DOF run failed: %s\n", scenario->c_str(),
                         v.failure_reason.c_str());
            return 1;
          }
          std::printf(
              "%s (%s): position RMS error %.3f m over %.1f m travelled (%.1f%%, limit %.0f%%), "
              "max %.3f m; heading RMS %.2f deg (limit %.0f deg): passed: %s\n  %s/verify.json\n",
              scenario->c_str(), v.vessel.c_str(), v.position_rms_error_m, v.distance_travelled_m,
              v.distance_travelled_m > 0 ? 100.0 * v.position_rms_error_m / v.distance_travelled_m
                                         : 0.0,
              100.0 * v.tolerance_fraction, v.max_position_error_m, v.heading_rms_error_deg,
              v.heading_tolerance_deg,
              v.passed             ? "true"
              : !v.position_passed ? "false (position)"
              : !v.heading_passed  ? "false (heading)"
                                   : "false",
              out->c_str());
          return v.passed ? 0 : 1;
        } catch (const usvsim::ConfigError& e) {
          for (const auto& d : e.diagnostics()) std::fprintf(stderr, "%s\n", d.str().c_str());
          return 2;
        }
      };
    }};

}  // namespace
