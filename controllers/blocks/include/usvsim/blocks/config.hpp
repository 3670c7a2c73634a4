// A small, strict reader for the controller configuration text the host passes to
// create(): the scenario's `controller.config` map re-emitted as YAML. Plugins use it so
// that they need nothing but this header (no yaml-cpp).
//
// Accepted subset of YAML: a map, in flow style ("{heading: {b0: 0.01, r1: 2}, surge:
// {kp: 300}}", may span lines) or block style (indented "key: value" lines, a nested map
// either indented below its key or in flow style on the key's line), nested at most one
// level (channel -> key: number). Values are numbers (decimal or exponent notation) or
// true/false (read as 1/0). Comments (#), a leading "---" and a trailing "..." are
// allowed. Keys are flattened to "channel.key". Anything else (sequences, strings, deeper
// nesting, duplicate keys, non-finite numbers) is a ConfigError naming line and column.
//
// Usage:
//   Config cfg = Config::parse(text);                 // throws ConfigError
//   double kp = cfg.number("surge.kp", 300.0, Bounds::positive());
//   cfg.finish();                                     // throws on keys never read
#pragma once

#include <charconv>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace usvsim::blocks {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Allowed range of a number; the message says "must be > 0" and the like.
struct Bounds {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  static Bounds any() { return {}; }
  static Bounds positive() { return {.lo = 0.0, .lo_open = true}; }
  static Bounds non_negative() { return {.lo = 0.0}; }
  static Bounds closed(double lo, double hi) { return {.lo = lo, .hi = hi}; }
  [[nodiscard]] bool contains(double v) const {
    const bool lo_ok = lo_open ? v > lo : v >= lo;
    const bool hi_ok = hi_open ? v < hi : v <= hi;
    return lo_ok && hi_ok;
  }
  [[nodiscard]] std::string describe() const {
    auto num = [](double x) {
      std::string s = std::to_string(x);
      while (!s.empty() && s.back() == '0') s.pop_back();
      if (!s.empty() && s.back() == '.') s.pop_back();
      return s;
    };
    const bool has_lo = std::isfinite(lo);
    const bool has_hi = std::isfinite(hi);
    if (has_lo && has_hi) {
      return std::string("in ") + (lo_open ? "(" : "[") + num(lo) + ", " + num(hi) +
             (hi_open ? ")" : "]");
    }
    if (has_lo) return std::string(lo_open ? "> " : ">= ") + num(lo);
    if (has_hi) return std::string(hi_open ? "< " : "<= ") + num(hi);
    return "finite";
  }
};

class Config {
 public:
  struct Entry {
    std::string key;  // "channel.key" or "key"
    double value = 0.0;
    int line = 0;  // 1-based position of the key in the text
    int col = 0;
  };

  // Parses `text`; an empty text or "{}" gives an empty config.
  static Config parse(std::string_view text);

  [[nodiscard]] bool contains(std::string_view key) const { return find(key) != nullptr; }
  [[nodiscard]] const std::vector<Entry>& entries() const { return entries_; }

  // The value of `key`, or `default_value` when absent. Marks the key as known; a value
  // outside `bounds` is a ConfigError.
  double number(std::string_view key, double default_value, const Bounds& bounds = Bounds::any()) {
    const std::optional<double> v = optional(key, bounds);
    return v ? *v : default_value;
  }
  // Same without a default (for values derived elsewhere when absent).
  std::optional<double> optional(std::string_view key, const Bounds& bounds = Bounds::any()) {
    known_.emplace_back(key);
    const Entry* e = find(key);
    if (e == nullptr) return std::nullopt;
    if (!bounds.contains(e->value)) {
      throw ConfigError(where(*e) + "value " + format_number(e->value) + " of key '" + e->key +
                        "' must be " + bounds.describe());
    }
    return e->value;
  }
  // A flag: 0 or 1 (true/false).
  bool flag(std::string_view key, bool default_value) {
    const std::optional<double> v = optional(key);
    if (!v) return default_value;
    if (*v != 0.0 && *v != 1.0) {
      throw ConfigError(where(*find(key)) + "key '" + std::string(key) +
                        "' must be true/false (or 1/0)");
    }
    return *v != 0.0;
  }

  // Throws a ConfigError naming every key that was never asked for, with the valid keys
  // of its channel (or the valid channels).
  void finish() const {
    std::string msg;
    for (const Entry& e : entries_) {
      bool known = false;
      for (const std::string& k : known_) known = known || k == e.key;
      if (known) continue;
      if (!msg.empty()) msg += "; ";
      msg += where(e) + "unknown key '" + e.key + "'" + suggestions(e.key);
    }
    if (!msg.empty()) throw ConfigError(msg);
  }

 private:
  [[nodiscard]] const Entry* find(std::string_view key) const {
    for (const Entry& e : entries_) {
      if (e.key == key) return &e;
    }
    return nullptr;
  }
  static std::string where(const Entry& e) {
    return "controller config line " + std::to_string(e.line) + ", column " +
           std::to_string(e.col) + ": ";
  }
  static std::string format_number(double v) {
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof(buf), v);
    return std::string(buf, res.ptr);
  }
  [[nodiscard]] std::string suggestions(const std::string& key) const {
    const size_t dot = key.find('.');
    const std::string channel = dot == std::string::npos ? std::string() : key.substr(0, dot + 1);
    std::string same;
    std::string channels;
    for (const std::string& k : known_) {
      const size_t kd = k.find('.');
      const std::string kc = kd == std::string::npos ? std::string() : k.substr(0, kd + 1);
      if (kc == channel) {
        const std::string leaf = k.substr(kc.size());
        if (same.find(" " + leaf + ",") == std::string::npos) same += " " + leaf + ",";
      }
      if (!kc.empty()) {
        const std::string ch = kc.substr(0, kc.size() - 1);
        if (channels.find(" " + ch + ",") == std::string::npos) channels += " " + ch + ",";
      }
    }
    if (!same.empty()) {
      same.pop_back();
      return channel.empty()
                 ? " (valid top-level keys:" + same + ")"
                 : " (valid keys of '" + channel.substr(0, channel.size() - 1) + "':" + same + ")";
    }
    if (!channels.empty()) {
      channels.pop_back();
      return " (valid sections:" + channels + ")";
    }
    return " (this controller takes no configuration)";
  }

  friend class ConfigParser;
  std::vector<Entry> entries_;
  std::vector<std::string> known_;
};

// Implementation of Config::parse (in the header so that plugins need no library).
class ConfigParser {
 public:
  explicit ConfigParser(std::string_view text) : text_(clean(text)) {}

  Config run() {
    Config cfg;
    cfg_ = &cfg;
    size_t p = skip_space(0);
    if (p >= text_.size()) return cfg;
    if (text_[p] == '{') {
      p = flow_map(p, "", 0);
      p = skip_space(p);
      if (p < text_.size()) fail(p, "unexpected text after the closing '}'");
    } else {
      block();
    }
    return cfg;
  }

 private:
  // Replaces comments, "---" and "..." document markers by spaces (positions stay put).
  static std::string clean(std::string_view in) {
    std::string s(in);
    size_t line_start = 0;
    while (line_start <= s.size()) {
      size_t end = s.find('\n', line_start);
      if (end == std::string::npos) end = s.size();
      bool in_quote = false;
      char quote = 0;
      for (size_t i = line_start; i < end; ++i) {
        const char c = s[i];
        if (in_quote) {
          if (c == quote) in_quote = false;
        } else if (c == '"' || c == '\'') {
          in_quote = true;
          quote = c;
        } else if (c == '#' && (i == line_start || s[i - 1] == ' ' || s[i - 1] == '\t')) {
          for (size_t j = i; j < end; ++j) s[j] = ' ';
          break;
        } else if (c == '\r') {
          s[i] = ' ';
        }
      }
      const std::string_view line(s.data() + line_start, end - line_start);
      const size_t first = line.find_first_not_of(' ');
      if (first == 0 && (line.substr(0, 3) == "---" || line.substr(0, 3) == "...")) {
        const bool marker_only = line.size() == 3 || line[3] == ' ';
        if (marker_only) {
          for (size_t j = line_start; j < line_start + 3; ++j) s[j] = ' ';
        }
      }
      line_start = end + 1;
    }
    return s;
  }

  [[noreturn]] void fail(size_t pos, const std::string& msg) const {
    int line = 1;
    int col = 1;
    position(pos, line, col);
    throw ConfigError("controller config line " + std::to_string(line) + ", column " +
                      std::to_string(col) + ": " + msg);
  }
  void position(size_t pos, int& line, int& col) const {
    line = 1;
    col = 1;
    for (size_t i = 0; i < pos && i < text_.size(); ++i) {
      if (text_[i] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
  }

  [[nodiscard]] size_t skip_space(size_t p) const {
    while (p < text_.size() && (text_[p] == ' ' || text_[p] == '\n' || text_[p] == '\t')) ++p;
    return p;
  }
  [[nodiscard]] size_t skip_blank(size_t p) const {  // within a line
    while (p < text_.size() && (text_[p] == ' ' || text_[p] == '\t')) ++p;
    return p;
  }
  static bool key_char(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || c == '.';
  }

  // Reads a plain or quoted key at p; returns the position after it.
  size_t key(size_t p, std::string& out) const {
    out.clear();
    if (p < text_.size() && (text_[p] == '"' || text_[p] == '\'')) {
      const char q = text_[p];
      const size_t end = text_.find(q, p + 1);
      if (end == std::string::npos || text_.substr(p, end - p).find('\n') != std::string::npos) {
        fail(p, "unterminated quoted key");
      }
      out = text_.substr(p + 1, end - p - 1);
      p = end + 1;
    } else {
      const size_t start = p;
      while (p < text_.size() && key_char(text_[p])) ++p;
      out = text_.substr(start, p - start);
    }
    if (out.empty()) {
      if (p < text_.size() && text_[p] == '-') fail(p, "sequences are not supported");
      fail(p, "expected a key");
    }
    for (char c : out) {
      if (!key_char(c)) fail(p, "key '" + out + "' contains a character outside [A-Za-z0-9_.-]");
    }
    return p;
  }

  // Converts a scalar token into a number.
  double scalar(size_t pos, const std::string& tok, const std::string& full_key) const {
    if (tok.empty()) fail(pos, "key '" + full_key + "' has no value (expected a number)");
    if (tok == "true" || tok == "True" || tok == "TRUE") return 1.0;
    if (tok == "false" || tok == "False" || tok == "FALSE") return 0.0;
    if (tok[0] == '[' || (tok[0] == '-' && (tok.size() == 1 || tok[1] == ' '))) {
      fail(pos, "key '" + full_key + "': sequences are not supported");
    }
    if (tok[0] == '{') fail(pos, "key '" + full_key + "': maps nest at most one level deep");
    const char* b = tok.data();
    const char* e = tok.data() + tok.size();
    if (*b == '+') ++b;
    double v = 0.0;
    const auto res = std::from_chars(b, e, v, std::chars_format::general);
    if (res.ec != std::errc() || res.ptr != e || b == e || *b == 'i' || *b == 'I' || *b == 'n' ||
        *b == 'N') {
      fail(pos, "value '" + tok + "' of key '" + full_key + "' is not a number");
    }
    if (!std::isfinite(v)) fail(pos, "value '" + tok + "' of key '" + full_key + "' is not finite");
    return v;
  }

  void add(size_t key_pos, const std::string& full_key, double v) {
    for (const Config::Entry& e : cfg_->entries_) {
      if (e.key == full_key) {
        fail(key_pos, "duplicate key '" + full_key + "' (first given at line " +
                          std::to_string(e.line) + ", column " + std::to_string(e.col) + ")");
      }
    }
    Config::Entry entry;
    entry.key = full_key;
    entry.value = v;
    position(key_pos, entry.line, entry.col);
    cfg_->entries_.push_back(std::move(entry));
  }

  // Flow map starting at the '{' at p; returns the position after the '}'.
  size_t flow_map(size_t p, const std::string& prefix, int depth) {
    ++p;  // '{'
    p = skip_space(p);
    if (p < text_.size() && text_[p] == '}') return p + 1;
    for (;;) {
      p = skip_space(p);
      std::string k;
      const size_t kpos = p;
      p = key(p, k);
      p = skip_blank(p);
      if (p >= text_.size() || text_[p] != ':') fail(p, "expected ':' after key '" + k + "'");
      p = skip_space(p + 1);
      const std::string full = prefix + k;
      if (p < text_.size() && text_[p] == '{') {
        if (depth >= 1) fail(p, "key '" + full + "': maps nest at most one level deep");
        p = flow_map(p, full + ".", depth + 1);
      } else {
        const size_t vpos = p;
        while (p < text_.size() && text_[p] != ',' && text_[p] != '}' && text_[p] != '{') ++p;
        std::string tok = text_.substr(vpos, p - vpos);
        while (!tok.empty() && (tok.back() == ' ' || tok.back() == '\n' || tok.back() == '\t')) {
          tok.pop_back();
        }
        if (p < text_.size() && text_[p] == '{') fail(p, "unexpected '{'");
        add(kpos, full, scalar(vpos, tok, full));
      }
      p = skip_space(p);
      if (p >= text_.size()) fail(p, "missing '}' at the end of the text");
      if (text_[p] == ',') {
        p = skip_space(p + 1);
        if (p < text_.size() && text_[p] == '}') return p + 1;  // trailing comma
        continue;
      }
      if (text_[p] == '}') return p + 1;
      fail(p, "expected ',' or '}'");
    }
  }

  // Block style: one key per line.
  void block() {
    size_t line_start = 0;
    int base_indent = -1;
    std::string channel;  // open channel (a key with an empty value), or empty
    size_t channel_pos = 0;
    bool channel_has_children = false;
    int child_indent = -1;
    auto close_channel = [&]() {
      if (!channel.empty() && !channel_has_children) {
        fail(channel_pos, "key '" + channel + "' has no value (expected a number or a map)");
      }
      channel.clear();
    };
    while (line_start < text_.size()) {
      size_t end = text_.find('\n', line_start);
      if (end == std::string::npos) end = text_.size();
      size_t p = line_start;
      while (p < end && text_[p] == ' ') ++p;
      if (p < end && text_[p] == '\t') fail(p, "tabs are not allowed for indentation");
      if (p >= end || skip_blank(p) >= end) {  // blank line
        line_start = end + 1;
        continue;
      }
      const int indent = static_cast<int>(p - line_start);
      if (base_indent < 0) base_indent = indent;
      std::string prefix;
      bool is_child = false;
      if (!channel.empty() && indent > base_indent) {
        if (child_indent < 0) child_indent = indent;
        if (indent != child_indent) fail(p, "inconsistent indentation");
        prefix = channel + ".";
        is_child = true;
        channel_has_children = true;
      } else {
        if (indent != base_indent) fail(p, "unexpected indentation");
        close_channel();
        child_indent = -1;
      }
      std::string k;
      const size_t kpos = p;
      p = key(p, k);
      p = skip_blank(p);
      if (p >= end || text_[p] != ':') fail(p, "expected ':' after key '" + k + "'");
      p = skip_blank(p + 1);
      const std::string full = prefix + k;
      if (p >= end) {
        if (is_child) fail(kpos, "key '" + full + "': maps nest at most one level deep");
        channel = k;
        channel_pos = kpos;
        channel_has_children = false;
      } else if (text_[p] == '{') {
        if (is_child) fail(p, "key '" + full + "': maps nest at most one level deep");
        // The flow map may span lines; the block continues on the line after its '}'.
        p = skip_blank(flow_map(p, full + ".", 1));
        if (p < text_.size() && text_[p] != '\n') {
          fail(p, "unexpected text after the closing '}'");
        }
        end = p;
      } else {
        std::string tok = text_.substr(p, end - p);
        while (!tok.empty() && (tok.back() == ' ' || tok.back() == '\t')) tok.pop_back();
        add(kpos, full, scalar(p, tok, full));
      }
      line_start = end + 1;
    }
    close_channel();
  }

  std::string text_;
  Config* cfg_ = nullptr;
};

inline Config Config::parse(std::string_view text) { return ConfigParser(text).run(); }

}  // namespace usvsim::blocks
