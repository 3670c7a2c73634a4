// usvsim schema: the scenario keys, printed from the field tables the loader reads
// (field_docs.hpp). `--section NAME` prints one section's markdown table; `--update FILE`
// rewrites the <!-- fields: NAME --> blocks of a markdown file (scenarios/README.md) in place.
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "command_registry.hpp"
#include "usvsim/field_docs.hpp"

namespace {

struct SchemaOptions {
  std::string section;
  std::string update;
};

int print_tables(const SchemaOptions& o) {
  if (!o.section.empty()) {
    const auto table = usvsim::scenario_field_table(o.section);
    if (!table) {
      std::fprintf(stderr, "schema: no field table for section '%s'\n", o.section.c_str());
      return 2;
    }
    std::fputs(table->c_str(), stdout);
    return 0;
  }
  for (const auto& name : usvsim::scenario_field_sections()) {
    std::printf("## `%s`\n\n%s\n", name.c_str(), usvsim::scenario_field_table(name)->c_str());
  }
  return 0;
}

int update_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "schema: cannot read %s\n", path.c_str());
    return 2;
  }
  std::stringstream buf;
  buf << in.rdbuf();
  in.close();
  std::vector<std::string> unknown;
  const std::string text = usvsim::update_field_blocks(buf.str(), &unknown);
  for (const auto& u : unknown) {
    std::fprintf(stderr, "schema: %s: no field table for block '%s'\n", path.c_str(), u.c_str());
  }
  if (!unknown.empty()) return 2;
  std::ofstream out(path, std::ios::trunc);
  out << text;
  if (!out) {
    std::fprintf(stderr, "schema: cannot write %s\n", path.c_str());
    return 1;
  }
  return 0;
}

}  // namespace

usvsim::cli::CommandRegistrar reg{
    "schema", 85, [](CLI::App& app) -> usvsim::cli::RunFn {
      auto* sub = app.add_subcommand(
          "schema", "Print the scenario keys (unit, default, range, doc) as markdown tables");
      auto o = std::make_shared<SchemaOptions>();
      sub->add_option("--section", o->section, "one section, e.g. environment.wind");
      sub->add_option("--update", o->update,
                      "rewrite the generated key tables of this markdown file in place");
      return [o]() -> int { return o->update.empty() ? print_tables(*o) : update_file(o->update); };
    }};
