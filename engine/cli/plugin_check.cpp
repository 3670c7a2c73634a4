// The controller plugin check of `validate` and `run` (plugin_check.hpp).
#include "plugin_check.hpp"

#include <yaml-cpp/yaml.h>

#include <exception>
#include <string>

#include "usvsim/isolation.hpp"
#include "usvsim/plugin_host.hpp"

namespace usvsim::cli {

void check_plugin(const ScenarioSpec& spec, std::vector<Diagnostic>& diags, bool crashes,
                  double timeout_s) {
  if (!spec.controller) return;
  const ControllerSpec& c = *spec.controller;
  IsolatedRun job;
  job.controller = c.plugin;
  job.body = [&c](volatile double*) {
    RunResult r;
    try {
      auto plugin = ControllerPlugin::load(c.plugin, c.config_yaml);
      plugin.reset();
    } catch (const std::exception& e) {
      r.failed = true;
      r.failure_reason = e.what();
    }
    return r;
  };
  IsolationOptions iso;
  iso.timeout_s = timeout_s;
  const auto res = run_isolated({job}, iso);
  const RunResult& r = res.front().result;
  if (!r.failed || (!crashes && (res.front().died || res.front().interrupted))) return;
  Diagnostic d = c.where;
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

}  // namespace usvsim::cli
