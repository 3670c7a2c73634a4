// usvsim validate FILE...: load and compile scenarios (and suites), load each referenced
// controller plugin (ABI check, create with the scenario's config, destroy: in a child
// process, so a plugin that crashes while loading is a diagnostic, not a crash), print
// FILE: ok or FILE:LINE:COL: error: MESSAGE lines; exit 2 on any error.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "command_registry.hpp"
#include "usvsim/isolation.hpp"
#include "usvsim/model.hpp"
#include "usvsim/plugin_host.hpp"
#include "usvsim/scenario.hpp"

namespace {

// Loads the scenario's controller plugin and creates (then destroys) a controller from its
// config, in a child process; a problem becomes a diagnostic at the scenario's `controller`
// section (file:line:col of the file that set it).
void check_plugin(const usvsim::ScenarioSpec& spec, std::vector<usvsim::Diagnostic>& diags) {
  if (!spec.controller) return;
  const usvsim::ControllerSpec& c = *spec.controller;
  usvsim::IsolatedRun job;
  job.controller = c.plugin;
  job.body = [&c](volatile double*) {
    usvsim::RunResult r;
    try {
      auto plugin = usvsim::ControllerPlugin::load(c.plugin, c.config_yaml);
      plugin.reset();
    } catch (const std::exception& e) {
      r.failed = true;
      r.failure_reason = e.what();
    }
    return r;
  };
  usvsim::IsolationOptions iso;
  iso.timeout_s = 30.0;  // loading and creating a controller takes milliseconds
  const auto res = usvsim::run_isolated({job}, iso);
  const usvsim::RunResult& r = res.front().result;
  if (!r.failed) return;
  usvsim::Diagnostic d = c.where;
  std::string msg = r.failure_reason;
  // The plugin's position is in the re-serialised config text, not the scenario: drop it
  // and point at the key it names ('heading.wox') in the file that set the controller.
  const std::string pos_prefix = "controller config line ";
  if (const auto p = msg.find(pos_prefix); p != std::string::npos) {
    if (const auto colon = msg.find(": ", p); colon != std::string::npos) {
      msg.erase(p, colon + 2 - p);
    }
  }
  try {
    const YAML::Node root = YAML::LoadFile(c.where.file);
    for (size_t q = msg.find('\''); q != std::string::npos; q = msg.find('\'', q + 1)) {
      const size_t e = msg.find('\'', q + 1);
      if (e == std::string::npos) break;
      const std::string key = msg.substr(q + 1, e - q - 1);
      YAML::Node n = root["controller"]["config"];
      YAML::Mark mark;
      bool found = !key.empty() && n.IsMap();
      for (size_t a = 0; found && a <= key.size();) {
        size_t b = key.find('.', a);
        if (b == std::string::npos) b = key.size();
        const std::string part = key.substr(a, b - a);
        bool hit = false;
        if (n.IsMap()) {
          for (const auto& kv : n) {
            if (kv.first.IsScalar() && kv.first.Scalar() == part) {
              mark = kv.first.Mark();
              n = kv.second;
              hit = true;
              break;
            }
          }
        }
        found = hit;
        a = b + 1;
      }
      if (found && !mark.is_null()) {
        d.line = mark.line + 1;
        d.col = mark.column + 1;
        msg = "controller.config." + key + ": " + msg;
        break;
      }
      q = e;
    }
  } catch (const std::exception&) {
  }
  d.message = msg.rfind("controller.config.", 0) == 0 ? msg : "controller: " + msg;
  diags.push_back(d);
}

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
            check_plugin(spec, all);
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
    check_plugin(spec, diags);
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
