// Checks of a YAML file's text before and around yaml-cpp's parser (private to yaml_reader.cpp):
// inputs that yaml-cpp 0.7 would spin on or accept silently, each found by tests/fuzz.
#pragma once

#include <yaml-cpp/mark.h>

#include <optional>
#include <string>

#include "usvsim/diagnostic.hpp"

namespace usvsim {

// A control character (NUL and the others but tab, CR, LF) anywhere, or a document whose first
// token is ','; nullopt when the text is fit to parse.
std::optional<Diagnostic> check_yaml_text(const std::string& file, const std::string& text);

// One pass of yaml-cpp's event parser over at most the first two documents of `text`.
struct DocumentScan {
  YAML::Mark first;  // the first document's first node (a null Mark when it is empty)
  // Where the second document starts, if there is one (a null Mark when it is empty).
  std::optional<YAML::Mark> second;
  // Where the first document passed `max_nodes` nodes (aliases unexpanded), if it did.
  std::optional<YAML::Mark> too_many_nodes;
};
DocumentScan scan_documents(const std::string& text, long max_nodes);

}  // namespace usvsim
