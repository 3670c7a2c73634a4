// `usvsim plugins`: the controller plugins found in the search path, with name, ABI version
// and path; incompatible libraries are listed with the reason. `usvsim plugins --config NAME`:
// the configuration keys and defaults plugin NAME reports (ABI 1.4), as JSON.
#include <charconv>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "command_registry.hpp"
#include "usvsim/plugin_host.hpp"

namespace {

int run_plugins(bool show_path) {
  if (show_path) {
    std::printf("search path (first match wins):\n");
    for (const auto& dir : usvsim::plugin_search_path()) std::printf("  %s\n", dir.c_str());
    std::printf("\n");
  }
  const auto plugins = usvsim::list_plugins();
  if (plugins.empty()) {
    std::printf("no controller plugins (usvsim_controller_*.so) found; set USVSIM_PLUGIN_PATH\n");
    return 0;
  }
  std::printf("%-20s %-6s %-9s %s\n", "NAME", "ABI", "STATUS", "PATH");
  for (const auto& p : plugins) {
    const std::string abi = p.compatible ? usvsim::abi_version_string(p.abi_version) : "-";
    const char* status = !p.compatible ? "error" : (p.shadowed ? "shadowed" : "ok");
    std::printf("%-20s %-6s %-9s %s\n", p.name.c_str(), abi.c_str(), status, p.path.c_str());
    if (!p.compatible) {
      std::printf("  %s\n", p.error.c_str());
    } else if (!p.description.empty()) {
      std::printf("  %s\n", p.description.c_str());
    }
  }
  std::printf("\nhost controller ABI %s\n",
              usvsim::abi_version_string(USVSIM_CONTROLLER_ABI_VERSION).c_str());
  return 0;
}

// s as a JSON string literal.
std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\u%04x", static_cast<unsigned>(c));
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

// {"plugin": NAME, "abi": "1.4", "keys": [{"key", "kind", "default", "unit", "doc"}, ...]}, one
// key a line, in the plugin's order; "keys": null for a plugin that reports no table (ABI < 1.4).
// Defaults in the shortest form that reads back as the same double (std::to_chars).
int run_plugin_config(const std::string& name) {
  std::optional<usvsim::PluginConfigKeys> keys;
  try {
    keys = usvsim::plugin_config_keys(name);
  } catch (const usvsim::PluginError& e) {
    std::fprintf(stderr, "usvsim plugins --config: %s\n", e.what());
    return 1;
  }
  std::printf("{\"plugin\": %s, \"host_abi\": \"%s\", \"keys\": ", json_string(name).c_str(),
              usvsim::abi_version_string(USVSIM_CONTROLLER_ABI_VERSION).c_str());
  if (!keys) {
    std::printf("null}\n");
    return 0;
  }
  std::printf("[");
  for (size_t i = 0; i < keys->size(); ++i) {
    const usvsim::PluginConfigKey& k = (*keys)[i];
    char num[32];
    const auto res = std::to_chars(num, num + sizeof(num) - 1, k.default_value);
    *res.ptr = '\0';
    std::printf(
        "%s\n  {\"key\": %s, \"kind\": \"%s\", \"default\": %s, \"unit\": %s, "
        "\"doc\": %s}",
        i == 0 ? "" : ",", json_string(k.key).c_str(),
        k.kind == USVSIM_KEY_FLAG ? "flag" : "number", num, json_string(k.unit).c_str(),
        json_string(k.doc).c_str());
  }
  std::printf("\n]}\n");
  return 0;
}

usvsim::cli::CommandRegistrar reg{
    "plugins", 50, [](CLI::App& app) -> usvsim::cli::RunFn {
      auto* sub =
          app.add_subcommand("plugins", "List the controller plugins found (name, ABI, path)");
      auto show_path = std::make_shared<bool>(false);
      sub->add_flag("--search-path", *show_path, "Also print the directories searched, in order");
      auto config = std::make_shared<std::string>();
      sub->add_option("--config", *config,
                      "Print plugin NAME's configuration keys and defaults (ABI 1.4) as JSON");
      return [show_path, config]() -> int {
        return config->empty() ? run_plugins(*show_path) : run_plugin_config(*config);
      };
    }};

}  // namespace
