#include "usvsim/yaml_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include "yaml_prescan.hpp"

namespace usvsim {

namespace {

std::string node_text(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "null";
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return "an unknown node";
}

// Strict number parse: the whole scalar must be a finite decimal number.
std::optional<double> parse_number(const YAML::Node& n) {
  if (!n.IsScalar()) return std::nullopt;
  const std::string& s = n.Scalar();
  if (s.empty()) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (errno != 0 || end == s.c_str() || *end != '\0' || !std::isfinite(v)) return std::nullopt;
  // Reject hex floats and similar oddities that strtod accepts.
  for (char c : s) {
    if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+' ||
          c == 'e' || c == 'E'))
      return std::nullopt;
  }
  return v;
}

std::string format_number(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace

namespace {

// Scenario, suite, vessel and map files are small (the largest shipped one is a few KiB); a
// limit keeps a mistaken argument (a log, an image) from taking minutes and gigabytes.
constexpr std::uintmax_t kMaxYamlBytes = 4u << 20;

std::string key_text(const YAML::Node& k) {
  return k.IsScalar() ? k.Scalar() : std::string("(non-scalar key)");
}

// A scenario file has a few hundred nodes; aliases can make a small file expand to an
// exponential tree ("billion laughs": 8 lines of 10 aliases each = 10^8 nodes, 11 s to
// walk). Every walk over a document (the duplicate-key check below, then the loaders) visits
// the expanded tree, so the expansion is bounded once, here.
constexpr long kMaxExpandedNodes = 100000;

// yaml-cpp keeps every pair of a mapping, duplicates included, and a lookup finds the first:
// a repeated key would be silently ignored. Records each repeat with both lines. Returns
// false when the walk passes kMaxExpandedNodes (`budget` counts down).
bool find_duplicate_keys(const YAML::Node& n, YamlFile& file, long& budget, int depth = 0) {
  if (--budget < 0) return false;
  if (depth > 64) return true;
  if (n.IsMap()) {
    std::vector<std::pair<std::string, YAML::Mark>> seen;
    for (const auto& kv : n) {
      if (kv.first.IsScalar()) {
        const std::string k = kv.first.Scalar();
        const auto it =
            std::find_if(seen.begin(), seen.end(), [&](const auto& s) { return s.first == k; });
        if (it != seen.end()) {
          file.error(kv.first.Mark(), "duplicate key '" + key_text(kv.first) +
                                          "' (first given at line " +
                                          std::to_string(it->second.line + 1) + ")");
        } else {
          seen.emplace_back(k, kv.first.Mark());
        }
      }
      if (!find_duplicate_keys(kv.second, file, budget, depth + 1)) return false;
    }
  } else if (n.IsSequence()) {
    for (const auto& e : n)
      if (!find_duplicate_keys(e, file, budget, depth + 1)) return false;
  }
  return true;
}

// Why `path` cannot be read as a YAML file: it does not exist, or it is not a regular file (a
// FIFO, a device such as /dev/zero or a folder would block or never end); nullopt when it is.
std::optional<std::string> file_problem(const std::filesystem::path& path) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (st.type() == std::filesystem::file_type::not_found) return "does not exist";
  if (ec) return "cannot be read: " + ec.message();
  switch (st.type()) {
    case std::filesystem::file_type::regular:
      return std::nullopt;
    case std::filesystem::file_type::directory:
      return "not a regular file (a folder)";
    case std::filesystem::file_type::fifo:
      return "not a regular file (a FIFO)";
    case std::filesystem::file_type::character:
    case std::filesystem::file_type::block:
      return "not a regular file (a device)";
    case std::filesystem::file_type::socket:
      return "not a regular file (a socket)";
    default:
      return "not a regular file";
  }
}

}  // namespace

YamlFile::YamlFile(std::filesystem::path path) : path_(std::move(path)) {
  if (auto why = file_problem(path_)) {
    if (*why == "does not exist") why = "cannot open file: it does not exist";
    diags_.push_back({path_.string(), 0, 0, std::move(*why)});
    return;
  }
  std::error_code ec;
  const auto size = std::filesystem::file_size(path_, ec);
  if (!ec && size > kMaxYamlBytes) {
    diags_.push_back({path_.string(), 0, 0,
                      "file too large (" + std::to_string(size) + " bytes; at most " +
                          std::to_string(kMaxYamlBytes) + ")"});
    return;
  }
  std::ifstream in(path_);
  if (!in) {
    diags_.push_back({path_.string(), 0, 0, "cannot open file"});
    return;
  }
  std::stringstream buf;
  buf << in.rdbuf();
  const std::string text = buf.str();
  if (auto d = check_yaml_text(path_.string(), text)) {  // yaml_prescan.cpp
    diags_.push_back(std::move(*d));
    return;
  }
  try {
    const DocumentScan scan = scan_documents(text, kMaxExpandedNodes);  // yaml_prescan.cpp
    if (scan.too_many_nodes) {
      const YAML::Mark& m = *scan.too_many_nodes;
      diags_.push_back({path_.string(), m.line + 1, m.column + 1,
                        "more than " + std::to_string(kMaxExpandedNodes) +
                            " nodes (values, lists, maps) in the document: refused (a scenario, "
                            "suite, vessel or map file has at most a few thousand)"});
      return;
    }
    if (scan.second) {
      const YAML::Mark& m = *scan.second;
      const auto at = static_cast<size_t>(m.pos);
      const bool stray_comma = !m.is_null() && at < text.size() && text[at] == ',';
      diags_.push_back(
          {path_.string(), m.is_null() ? 0 : m.line + 1, m.is_null() ? 0 : m.column + 1,
           stray_comma ? "YAML syntax error: ',' after the end of the document "
                         "(outside any flow collection)"
                       : "a second YAML document (a file holds one document; "
                         "the first starts at line " +
                             std::to_string(scan.first.is_null() ? 1 : scan.first.line + 1) + ")"});
      return;
    }
    root_ = YAML::Load(text);
    long budget = kMaxExpandedNodes;
    if (!find_duplicate_keys(root_, *this, budget)) {
      diags_.push_back({path_.string(), 0, 0,
                        "the document expands to more than " + std::to_string(kMaxExpandedNodes) +
                            " nodes through its aliases (*name): refused"});
      return;
    }
    if (!diags_.empty()) return;
    parsed_ = true;
  } catch (const YAML::Exception& e) {
    diags_.push_back(
        {path_.string(), e.mark.line + 1, e.mark.column + 1, "YAML syntax error: " + e.msg});
  }
}

void YamlFile::error(const YAML::Mark& mark, std::string message) {
  if (mark.is_null()) {
    diags_.push_back({path_.string(), 0, 0, std::move(message)});
  } else {
    diags_.push_back({path_.string(), mark.line + 1, mark.column + 1, std::move(message)});
  }
}

void YamlFile::error_at_top(std::string message) {
  diags_.push_back({path_.string(), 1, 1, std::move(message)});
}

void YamlFile::throw_if_errors() const {
  if (!diags_.empty()) throw ConfigError(diags_);
}

bool Range::contains(double v) const {
  if (lo_inclusive ? v < lo : v <= lo) return false;
  if (hi_inclusive ? v > hi : v >= hi) return false;
  return true;
}

std::string Range::describe() const {
  return hydro::describe_bounds(
      hydro::Bounds{.lo = lo, .hi = hi, .lo_open = !lo_inclusive, .hi_open = !hi_inclusive}, unit);
}

Range to_range(const hydro::Bounds& b, std::string_view unit) {
  return Range{
      .lo = b.lo, .hi = b.hi, .lo_inclusive = !b.lo_open, .hi_inclusive = !b.hi_open, .unit = unit};
}

MapReader::MapReader(YamlFile& file, const YAML::Node& node, std::string key_path,
                     bool optional_section)
    : file_(&file),
      node_(node.IsDefined() && !node.IsNull() ? node : YAML::Node(YAML::NodeType::Map)),
      path_(std::move(key_path)) {
  // A zombie (undefined) node cannot be copied or reset; it is replaced above.
  if (!node.IsDefined() || node.IsNull()) {
    valid_ = optional_section;
    if (!optional_section) {
      file_->error(
          node.IsDefined() ? node.Mark() : YAML::Mark::null_mark(),
          (path_.empty() ? std::string("document") : path_) + ": expected a map, got nothing");
    }
    return;
  }
  if (!node_.IsMap()) {
    valid_ = false;
    file_->error(node_.Mark(), (path_.empty() ? std::string("document") : path_) +
                                   ": expected a map of keys, got " + node_text(node_));
    node_.reset(YAML::Node(YAML::NodeType::Map));
  }
}

std::string MapReader::key_path(const std::string& key) const {
  if (key.empty()) return path_;
  return path_.empty() ? key : path_ + "." + key;
}

bool MapReader::has(const std::string& key) const {
  mentioned_.insert(key);
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) return true;
  }
  return false;
}

YAML::Node MapReader::lookup(const std::string& key) {
  consumed_.insert(key);
  // A missing key gives a valid node of type Undefined: operator[] on a const node would
  // give yaml-cpp's invalid "zombie" node, on which IsSequence() and friends throw
  // InvalidNode instead of our message (found by tests/fuzz); a default-constructed
  // YAML::Node would be a defined null.
  if (!has(key)) return YAML::Node(YAML::NodeType::Undefined);
  const YAML::Node& const_node = node_;
  return const_node[key];
}

YAML::Mark MapReader::mark() const { return node_.Mark(); }

YAML::Mark MapReader::mark_of(const std::string& key) const {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) {
      return it->second.Mark().is_null() ? it->first.Mark() : it->second.Mark();
    }
  }
  return node_.Mark();
}

void MapReader::error(const std::string& key, const std::string& message) {
  const std::string where = key_path(key);
  file_->error(key.empty() ? node_.Mark() : mark_of(key),
               (where.empty() ? std::string() : where + ": ") + message);
}

double MapReader::number(const std::string& key, double default_value, const Range& range) {
  auto v = optional_number(key, range);
  return v ? *v : default_value;
}

std::optional<double> MapReader::optional_number(const std::string& key, const Range& range) {
  YAML::Node n = lookup(key);
  if (!n.IsDefined()) return std::nullopt;
  auto v = parse_number(n);
  if (!v) {
    error(key, "expected " + range.describe() + ", got " + node_text(n));
    return std::nullopt;
  }
  if (!range.contains(*v)) {
    error(key, "expected " + range.describe() + ", got " + format_number(*v));
    return std::nullopt;
  }
  return v;
}

double MapReader::required_number(const std::string& key, const Range& range) {
  if (!has(key)) {
    consumed_.insert(key);
    error("", "missing required key '" + key + "' (" + range.describe() + ")");
    return std::isfinite(range.lo) ? range.lo : 0.0;
  }
  auto v = optional_number(key, range);
  return v ? *v : (std::isfinite(range.lo) ? range.lo : 0.0);
}

std::optional<int64_t> MapReader::optional_integer(const std::string& key, int64_t lo, int64_t hi) {
  YAML::Node n = lookup(key);
  if (!n.IsDefined()) return std::nullopt;
  const std::string expected =
      "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (!n.IsScalar()) {
    error(key, "expected " + expected + ", got " + node_text(n));
    return std::nullopt;
  }
  const std::string& s = n.Scalar();
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (s.empty() || errno != 0 || *end != '\0') {
    error(key, "expected " + expected + ", got " + node_text(n));
    return std::nullopt;
  }
  if (v < lo || v > hi) {
    error(key, "expected " + expected + ", got " + s);
    return std::nullopt;
  }
  return static_cast<int64_t>(v);
}

int64_t MapReader::integer(const std::string& key, int64_t default_value, int64_t lo, int64_t hi) {
  auto v = optional_integer(key, lo, hi);
  return v ? *v : default_value;
}

uint64_t MapReader::seed(const std::string& key, uint64_t default_value) {
  YAML::Node n = lookup(key);
  if (!n.IsDefined()) return default_value;
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    errno = 0;
    char* end = nullptr;
    const unsigned long long v = std::strtoull(s.c_str(), &end, 10);
    if (!s.empty() && s[0] != '-' && errno == 0 && *end == '\0') return v;
  }
  error(key, "expected a non-negative integer seed, got " + node_text(n));
  return default_value;
}

bool MapReader::boolean(const std::string& key, bool default_value) {
  YAML::Node n = lookup(key);
  if (!n.IsDefined()) return default_value;
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    if (s == "true") return true;
    if (s == "false") return false;
  }
  error(key, "expected true or false, got " + node_text(n));
  return default_value;
}

std::string MapReader::string(const std::string& key, const std::string& default_value) {
  YAML::Node n = lookup(key);
  if (!n.IsDefined()) return default_value;
  if (!n.IsScalar() || n.Scalar().empty()) {
    error(key, "expected a non-empty string, got " + node_text(n));
    return default_value;
  }
  if (auto why = string_value_problem(n.Scalar())) {
    error(key, "expected a text string, got " + *why);
    return default_value;
  }
  return n.Scalar();
}

std::string MapReader::required_string(const std::string& key) {
  if (!has(key)) {
    consumed_.insert(key);
    error("", "missing required key '" + key + "' (a string)");
    return {};
  }
  return string(key, {});
}

std::string MapReader::choice(const std::string& key, const std::string& default_value,
                              const std::vector<std::string>& choices) {
  YAML::Node n = lookup(key);
  if (!n.IsDefined()) return default_value;
  std::string list;
  for (size_t i = 0; i < choices.size(); ++i) list += (i ? " | " : "") + choices[i];
  if (n.IsScalar()) {
    for (const auto& c : choices) {
      if (n.Scalar() == c) return c;
    }
  }
  error(key, "expected one of " + list + ", got " + node_text(n));
  return default_value;
}

std::vector<double> MapReader::number_list(const std::string& key, size_t expected_len,
                                           const Range& range, bool required) {
  YAML::Node n = lookup(key);
  const std::string form = "a list of " + std::to_string(expected_len) + " numbers";
  if (!n.IsDefined()) {
    if (required) error("", "missing required key '" + key + "' (" + form + ")");
    return {};
  }
  if (!n.IsSequence() || n.size() != expected_len) {
    error(key, "expected " + form + ", got " + node_text(n) +
                   (n.IsSequence() ? " of length " + std::to_string(n.size()) : ""));
    return {};
  }
  std::vector<double> out;
  for (size_t i = 0; i < n.size(); ++i) {
    auto v = scalar_number(*file_, n[i], key_path(key) + "[" + std::to_string(i) + "]", range);
    if (!v) return {};
    out.push_back(*v);
  }
  return out;
}

std::optional<std::filesystem::path> MapReader::file_path(const std::string& key, bool required) {
  if (!has(key)) {
    consumed_.insert(key);
    if (required) error("", "missing required key '" + key + "' (a file path)");
    return std::nullopt;
  }
  const std::string rel = string(key, {});
  if (rel.empty()) return std::nullopt;
  std::filesystem::path p = rel;
  if (p.is_relative()) p = file_->dir() / p;
  if (auto why = file_problem(p)) {
    const bool missing = why->rfind("does", 0) == 0;
    error(key, "file '" + rel + "' " + (missing ? "" : "is ") + *why + " (resolved to " +
                   p.lexically_normal().string() + ")");
    return std::nullopt;
  }
  return p.lexically_normal();
}

MapReader MapReader::map(const std::string& key, bool required) {
  YAML::Node n = lookup(key);
  if (!n.IsDefined() && required) {
    error("", "missing required section '" + key + "'");
  }
  return MapReader(*file_, n, key_path(key), true);
}

YAML::Node MapReader::raw(const std::string& key) { return lookup(key); }

void MapReader::finish() {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (!it->first.IsScalar()) {
      file_->error(it->first.Mark(), key_path("") + ": keys must be plain strings");
      continue;
    }
    const std::string& k = it->first.Scalar();
    if (consumed_.count(k) == 0) {
      std::set<std::string> allowed = consumed_;
      allowed.insert(mentioned_.begin(), mentioned_.end());
      std::string known;
      for (const auto& c : allowed) known += (known.empty() ? "" : ", ") + c;
      file_->error(it->first.Mark(),
                   "unknown key '" + key_path(k) + "'" +
                       (known.empty() ? "" : " (expected one of: " + known + ")"));
    }
  }
}

std::optional<std::string> string_value_problem(std::string_view s) {
  char buf[64];
  for (size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f) {
        std::snprintf(buf, sizeof(buf), "control character 0x%02x at byte %zu", c, i);
        return std::string(buf);
      }
      ++i;
      continue;
    }
    // UTF-8 (RFC 3629): lead byte, continuation bytes 10xxxxxx, no overlong forms, no
    // surrogates (U+D800..U+DFFF), nothing above U+10FFFF.
    size_t len = 0;
    uint32_t cp = 0;
    if (c >= 0xc2 && c <= 0xdf) {
      len = 2;
      cp = c & 0x1fu;
    } else if (c >= 0xe0 && c <= 0xef) {
      len = 3;
      cp = c & 0x0fu;
    } else if (c >= 0xf0 && c <= 0xf4) {
      len = 4;
      cp = c & 0x07u;
    }
    bool ok = len > 0 && i + len <= s.size();
    for (size_t k = 1; ok && k < len; ++k) {
      const auto cc = static_cast<unsigned char>(s[i + k]);
      if ((cc & 0xc0u) != 0x80u) ok = false;
      cp = (cp << 6) | (cc & 0x3fu);
    }
    if (ok && ((len == 3 && (cp < 0x800 || (cp >= 0xd800 && cp <= 0xdfff))) ||
               (len == 4 && (cp < 0x10000 || cp > 0x10ffff))))
      ok = false;
    if (!ok) {
      std::snprintf(buf, sizeof(buf), "invalid UTF-8 (byte 0x%02x at byte %zu)", c, i);
      return std::string(buf);
    }
    // The C1 controls U+0080..U+009F (NEL U+0085 is a line break to some readers) are control
    // characters as much as the C0 ones.
    if (len == 2 && cp <= 0x9f) {
      std::snprintf(buf, sizeof(buf), "control character U+%04X at byte %zu",
                    static_cast<unsigned>(cp), i);
      return std::string(buf);
    }
    i += len;
  }
  return std::nullopt;
}

std::optional<double> scalar_number(YamlFile& file, const YAML::Node& node, const std::string& what,
                                    const Range& range) {
  auto v = parse_number(node);
  if (!v || !range.contains(*v)) {
    file.error(node.Mark(), what + ": expected " + range.describe() + ", got " +
                                (v ? format_number(*v) : node_text(node)));
    return std::nullopt;
  }
  return v;
}

}  // namespace usvsim
