// usvsim: one executable, one subcommand per task (validate, run, verify, path, plugins,
// bench, render). Each subcommand lives in its own cmd_*.cpp and registers itself.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>
#include <map>
#include <string>

#include "cli_checks.hpp"
#include "command_registry.hpp"

namespace usvsim::cli {
std::vector<CommandEntry>& command_registry() {
  static std::vector<CommandEntry> registry;
  return registry;
}
}  // namespace usvsim::cli

namespace {

// Standard output is checked like any output file (cli_checks.hpp): exit 1 when it could not be
// written, unless the command already failed with another code.
int checked_stdout(const std::string& command, int rc) {
  if (usvsim::cli::flush_stdout(command)) return rc;
  return rc != 0 ? rc : 1;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace usvsim::cli;
  CLI::App app{"usvsim: headless 6-DOF unmanned surface vessel simulator"};
  app.set_version_flag("--version", std::string("usvsim ") + USVSIM_VERSION);
  app.require_subcommand(1);

  auto& entries = command_registry();
  std::sort(entries.begin(), entries.end(),
            [](const CommandEntry& a, const CommandEntry& b) { return a.order < b.order; });
  std::map<CLI::App*, RunFn> runners;
  for (auto& e : entries) {
    const size_t before = app.get_subcommands({}).size();
    RunFn fn = e.setup(app);
    auto subs = app.get_subcommands({});
    if (subs.size() > before) runners[subs.back()] = std::move(fn);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version print and exit 0; every other parse error is bad input: exit 2, the
    // same code as a scenario error, whatever CLI11's own code for it (105, 106, ...).
    const int code = app.exit(e);
    return checked_stdout("", code == 0 ? 0 : 2);
  }
  for (auto* sub : app.get_subcommands()) {
    auto it = runners.find(sub);
    if (it == runners.end()) continue;
    int rc = 1;
    try {
      rc = it->second();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "usvsim: error: %s\n", e.what());
    }
    return checked_stdout(sub->get_name(), rc);
  }
  return 1;
}
