// Checks of a YAML file's text around yaml-cpp's parser: see yaml_prescan.hpp (split from
// yaml_reader.cpp).
#include "yaml_prescan.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <cctype>
#include <cstdio>
#include <sstream>

namespace usvsim {

namespace {

std::optional<Diagnostic> check_control_characters(const std::string& file,
                                                   const std::string& text) {
  // YAML is text: a NUL or another control character is refused before parsing (yaml-cpp
  // 0.7 can spin for minutes on a NUL inside a flow mapping: found by tests/fuzz).
  int line = 1, col = 1;
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof(hex), "0x%02x", c);
      return Diagnostic{
          file, line, col,
          std::string("control character ") + hex + " in the file (a YAML file is text)"};
    }
    if (c == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return std::nullopt;
}

std::optional<Diagnostic> check_leading_comma(const std::string& file, const std::string& text) {
  // yaml-cpp 0.7 never returns from a document whose first token is ',' (found by
  // tests/fuzz): refuse it here. Document starts: the file's start and after each `---`.
  size_t i = 0;
  int ln = 1, cl = 1;
  bool at_doc_start = true;
  auto advance = [&](size_t k) {
    for (size_t j = 0; j < k && i < text.size(); ++j, ++i) {
      if (text[i] == '\n') {
        ++ln;
        cl = 1;
      } else {
        ++cl;
      }
    }
  };
  while (i < text.size()) {
    const bool line_start = cl == 1;
    if (line_start && text.compare(i, 3, "---") == 0 &&
        (i + 3 == text.size() || std::isspace(static_cast<unsigned char>(text[i + 3])) != 0)) {
      advance(3);
      at_doc_start = true;
      continue;
    }
    const char c = text[i];
    if (at_doc_start) {
      if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
        advance(1);
        continue;
      }
      if (c == '#' || (line_start && c == '%')) {
        while (i < text.size() && text[i] != '\n') advance(1);
        continue;
      }
      if (c == ',') {
        return Diagnostic{file, ln, cl, "YAML syntax error: a document cannot start with ','"};
      }
      at_doc_start = false;
    }
    advance(1);
  }
  return std::nullopt;
}

// Thrown by NodeCounter to stop the parser once the budget is spent.
struct TooManyNodes {
  YAML::Mark mark;
};

// Notes the position of the first node a parsed document emits and counts the nodes, throwing
// TooManyNodes past `budget` (an alias counts once here: its expansion is bounded later).
class NodeCounter final : public YAML::EventHandler {
 public:
  explicit NodeCounter(long budget) : budget_(budget) {}
  bool any = false;
  YAML::Mark mark;
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { note(m); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { note(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                const std::string&) override {
    note(m);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    note(m);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    note(m);
  }
  void OnMapEnd() override {}

 private:
  void note(const YAML::Mark& m) {
    if (!any) mark = m;
    any = true;
    if (--budget_ < 0) throw TooManyNodes{m};
  }
  long budget_;
};

}  // namespace

// yaml-cpp's LoadAll never returns when a ',' follows a complete top-level document (`[a] ,`,
// `"x" ,`, `a` `...` `,`; found by tests/fuzz): the parser hands out an empty document without
// consuming the token, forever. Parsing at most two documents bounds that. The parser reads
// its input as it goes, so a budget of nodes also bounds the time a huge document takes to
// refuse (a 4 MiB flat list is about 10^6 nodes, seconds to build as a tree).
DocumentScan scan_documents(const std::string& text, long max_nodes) {
  DocumentScan out;
  std::istringstream in(text);
  YAML::Parser parser(in);
  NodeCounter first(max_nodes);
  try {
    if (!parser.HandleNextDocument(first)) return out;
  } catch (const TooManyNodes& e) {
    out.too_many_nodes = e.mark;
    return out;
  }
  out.first = first.any ? first.mark : YAML::Mark();
  NodeCounter second(0);  // its first node ends the scan
  try {
    if (!parser.HandleNextDocument(second)) return out;
  } catch (const TooManyNodes&) {
  }
  out.second = second.any ? second.mark : YAML::Mark();
  return out;
}

std::optional<Diagnostic> check_yaml_text(const std::string& file, const std::string& text) {
  if (auto d = check_control_characters(file, text)) return d;
  return check_leading_comma(file, text);
}

}  // namespace usvsim
