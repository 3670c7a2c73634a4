// usvsim validate FILE...: load and compile scenarios (and suites), load each referenced
// controller plugin (ABI check, create with the scenario's config, destroy: in a child
// process, so a plugin that crashes while loading is a diagnostic, not a crash), print
// FILE: ok or FILE:LINE:COL: error: MESSAGE lines; exit 2 on any error.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "command_registry.hpp"
#include "plugin_check.hpp"
#include "usvsim/model.hpp"
#include "usvsim/scenario.hpp"

namespace {

// Returns the diagnostics of one file (a scenario, or a suite and every run it implies).
std::vector<usvsim::Diagnostic> validate_one(const std::string& path) {
  try {
    if (usvsim::is_suite_file(path)) {
      const auto suite = usvsim::load_suite(path);
      std::vector<usvsim::Diagnostic> all;
      for (const auto& c : suite.cases) {
        for (const auto& ctrl : suite.controllers) {
          try {
            const auto spec = usvsim::load_scenario(c.scenario, {ctrl.file});
            (void)usvsim::compile(spec);
            usvsim::cli::check_plugin(spec, all);
          } catch (const usvsim::ConfigError& e) {
            all.insert(all.end(), e.diagnostics().begin(), e.diagnostics().end());
          }
        }
      }
      // The same vessel or map error reached through several runs is reported once.
      std::vector<usvsim::Diagnostic> unique;
      for (const auto& d : all) {
        const bool seen =
            std::any_of(unique.begin(), unique.end(),
                        [&](const usvsim::Diagnostic& u) { return u.str() == d.str(); });
        if (!seen) unique.push_back(d);
      }
      return unique;
    }
    const auto spec = usvsim::load_scenario(path);
    (void)usvsim::compile(spec);
    std::vector<usvsim::Diagnostic> diags;
    usvsim::cli::check_plugin(spec, diags);
    return diags;
  } catch (const usvsim::ConfigError& e) {
    return e.diagnostics();
  } catch (const std::exception& e) {
    return {{path, 0, 0, e.what()}};
  }
  return {};
}

usvsim::cli::CommandRegistrar reg{
    "validate", 10, [](CLI::App& app) -> usvsim::cli::RunFn {
      auto* sub = app.add_subcommand(
          "validate",
          "Check scenario and suite files strictly (and the vessel and map files they reference)");
      auto files = std::make_shared<std::vector<std::string>>();
      sub->add_option("FILE", *files, "scenario or suite YAML files")->required();
      return [files]() -> int {
        int failed = 0;
        for (const auto& f : *files) {
          const auto diags = validate_one(f);
          if (diags.empty()) {
            std::printf("%s: ok\n", f.c_str());
          } else {
            ++failed;
            for (const auto& d : diags) std::printf("%s\n", d.str().c_str());
          }
        }
        return failed ? 2 : 0;  // the exit-code convention: 2 = bad input
      };
    }};

}  // namespace
