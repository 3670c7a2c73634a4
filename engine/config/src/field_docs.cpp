// The scenario sections' generated key tables (field_docs.hpp).
#include "usvsim/field_docs.hpp"

#include <utility>

#include "usvsim/guidance_params.hpp"
#include "usvsim/hydro/current.hpp"
#include "usvsim/hydro/wind.hpp"
#include "usvsim/scenario_fields.hpp"
#include "usvsim/vessel_fields.hpp"

namespace usvsim {

namespace field_docs_detail {

std::string unit_text(std::string_view unit) {
  if (unit.empty() || unit == "-") return "—";
  std::string out;
  for (std::size_t i = 0; i < unit.size(); ++i) {
    if (unit[i] == '^' && i + 1 < unit.size() && (unit[i + 1] == '2' || unit[i + 1] == '3')) {
      out += unit[i + 1] == '2' ? "²" : "³";
      ++i;
    } else {
      out += unit[i];
    }
  }
  return out;
}

std::string cell(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace field_docs_detail

namespace {

constexpr std::string_view kHeader =
    "| key | unit | default | range | notes |\n| --- | --- | --- | --- | --- |\n";

// Rows of a section that are sub-sections, not fields of its table.
constexpr std::string_view kEnvironmentMaps =
    "| `waves` | map | no waves | | `environment.waves` below |\n"
    "| `current` | map | no current | | `environment.current` below |\n"
    "| `wind` | map | no wind | | `environment.wind` below |\n";

std::vector<std::pair<std::string, std::string>> all_tables() {
  return {
      {"simulation", markdown_rows(kSimulationFields)},
      {"environment", markdown_rows(kEnvironmentFields) + std::string(kEnvironmentMaps)},
      {"environment.waves", markdown_rows(kWavesFields)},
      {"environment.current", markdown_rows(hydro::kCurrentSpecFields)},
      {"environment.wind", markdown_rows(hydro::kWindSpecFields)},
      {"sensors", markdown_rows(kSensorFields)},
      {"mission", markdown_rows(kMissionFields)},
      {"initial", markdown_rows(kInitialFields)},
      {"guidance", markdown_rows(kGuidanceFields)},
      {"allocation", markdown_rows(kAllocationFields)},
      {"output", markdown_rows(kOutputFields)},
      {"vessel.hull", markdown_rows(kHullCoefficientFields)},
      {"vessel.hull.damping_ratio", markdown_rows(kDampingRatioFields)},
      {"vessel.thrusters", markdown_rows(kThrusterFields)},
      {"vessel.electrical", markdown_rows(kElectricalFields)},
      {"vessel.windage", markdown_rows(hydro::kWindageFields)},
      {"vessel.reference_model", markdown_rows(kReferenceModelFields)},
  };
}

}  // namespace

std::optional<std::string> scenario_field_table(std::string_view section) {
  for (auto& [name, rows] : all_tables()) {
    if (name == section) return std::string(kHeader) + rows;
  }
  return std::nullopt;
}

std::vector<std::string> scenario_field_sections() {
  std::vector<std::string> out;
  for (auto& t : all_tables()) out.push_back(t.first);
  return out;
}

std::string update_field_blocks(std::string_view text, std::vector<std::string>* unknown) {
  constexpr std::string_view kOpen = "<!-- fields: ";
  constexpr std::string_view kClose = "<!-- /fields -->";
  std::string out;
  std::size_t pos = 0;
  while (true) {
    const std::size_t open = text.find(kOpen, pos);
    if (open == std::string_view::npos) break;
    const std::size_t name_end = text.find(" -->", open);
    const std::size_t body = text.find('\n', open);
    const std::size_t close = text.find(kClose, open);
    if (name_end == std::string_view::npos || body == std::string_view::npos ||
        close == std::string_view::npos || body > close) {
      break;
    }
    const std::string name(text.substr(open + kOpen.size(), name_end - open - kOpen.size()));
    out += text.substr(pos, body + 1 - pos);
    if (auto table = scenario_field_table(name)) {
      out += *table;
    } else {
      out += text.substr(body + 1, close - body - 1);
      if (unknown != nullptr) unknown->push_back(name);
    }
    pos = close;
  }
  out += text.substr(pos);
  return out;
}

}  // namespace usvsim
