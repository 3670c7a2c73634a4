#include "usvsim/outside_text.hpp"

#include <cstdint>

namespace usvsim {

namespace {

// Length of the UTF-8 sequence at s[i] and its code point; 0 when the bytes are not one
// (overlong forms, surrogates and values past U+10FFFF included).
size_t utf8_at(std::string_view s, size_t i, uint32_t& cp) {
  const auto b = [&](size_t k) { return static_cast<unsigned char>(s[i + k]); };
  const unsigned char c = b(0);
  size_t n = 0;
  uint32_t min = 0;
  if (c < 0x80) {
    cp = c;
    return 1;
  }
  if ((c & 0xE0) == 0xC0) {
    n = 2, cp = c & 0x1Fu, min = 0x80;
  } else if ((c & 0xF0) == 0xE0) {
    n = 3, cp = c & 0x0Fu, min = 0x800;
  } else if ((c & 0xF8) == 0xF0) {
    n = 4, cp = c & 0x07u, min = 0x10000;
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  for (size_t k = 1; k < n; ++k) {
    if ((b(k) & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (b(k) & 0x3Fu);
  }
  if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
  return n;
}

// Bytes of the terminal escape sequence starting with the ESC at s[i] (ECMA-48: CSI
// "ESC [" parameters and a final byte 0x40..0x7E; OSC/DCS/APC/PM/SOS "ESC ] ... BEL or ESC \";
// otherwise ESC and one character).
size_t escape_length(std::string_view s, size_t i) {
  size_t k = i + 1;
  if (k >= s.size()) return 1;
  const char intro = s[k];
  if (intro == '[') {
    for (++k; k < s.size(); ++k) {
      const auto c = static_cast<unsigned char>(s[k]);
      if (c >= 0x40 && c <= 0x7E) return k + 1 - i;
      if (c < 0x20 || c > 0x7E) return k - i;  // broken sequence: drop what came before
    }
    return s.size() - i;
  }
  if (intro == ']' || intro == 'P' || intro == '_' || intro == '^' || intro == 'X') {
    for (++k; k < s.size(); ++k) {
      if (s[k] == '\a') return k + 1 - i;
      if (s[k] == '\x1b' && k + 1 < s.size() && s[k + 1] == '\\') return k + 2 - i;
    }
    return s.size() - i;
  }
  return 2;
}

bool removed(uint32_t cp) {
  return cp == 0x7F || (cp >= 0x80 && cp <= 0x9F) || cp == 0x2028 || cp == 0x2029 ||
         (cp >= 0x202A && cp <= 0x202E) || (cp >= 0x2066 && cp <= 0x2069) || cp == 0xFEFF;
}

}  // namespace

std::string clean_line(std::string_view text, size_t max_bytes) {
  static constexpr std::string_view kCut = "…", kBad = "\xEF\xBF\xBD";  // U+2026, U+FFFD
  std::string out;
  bool space = false;  // a pending space (of a run of controls)
  for (size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == 0x1B) {
      i += escape_length(text, i);
      continue;
    }
    if (c < 0x20) {
      space = !out.empty();
      ++i;
      continue;
    }
    uint32_t cp = 0;
    const size_t n = utf8_at(text, i, cp);
    if (n == 0 || !removed(cp)) {
      if (space) out += ' ';
      space = false;
      out += n == 0 ? kBad : text.substr(i, n);
    }
    i += n == 0 ? 1 : n;
    if (out.size() > max_bytes + 4) break;  // enough to know that it is cut
  }
  if (out.size() > max_bytes) {
    size_t keep = max_bytes >= kCut.size() ? max_bytes - kCut.size() : 0;
    while (keep > 0 && (static_cast<unsigned char>(out[keep]) & 0xC0) == 0x80) --keep;
    out.resize(keep);
    out += max_bytes >= kCut.size() ? kCut : "";
  }
  return out;
}

std::string markdown_inline(std::string_view text) {
  static constexpr std::string_view kSpecial = "\\`*_[]<>|~&#";
  const auto alnum = [&](size_t i) {
    const auto c = static_cast<unsigned char>(text[i]);
    return (c >= '0' && c <= '9') || (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
  };
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    // An underscore inside a word (adrc_model) never delimits emphasis: left as it is.
    const bool intraword = c == '_' && i > 0 && i + 1 < text.size() && alnum(i - 1) && alnum(i + 1);
    if (!intraword && kSpecial.find(c) != std::string_view::npos) out += '\\';
    out += c;
  }
  return out;
}

}  // namespace usvsim
