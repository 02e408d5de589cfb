// Escaping for the HTML report; see html_escape.hpp.
#include "reports/html_escape.hpp"

#include <cctype>

namespace offrisk::reports {

namespace {

// the code point of the bidirectional control at s[i] in UTF-8 (U+200E, U+200F, U+202A to
// U+202E, U+2066 to U+2069: E2 80 8E/8F, E2 80 AA-AE, E2 81 A6-A9), or 0
unsigned bidi_control_at(std::string_view s, std::size_t i) {
  if (i + 2 >= s.size() || s[i] != '\xE2') return 0;
  const auto b1 = static_cast<unsigned char>(s[i + 1]), b2 = static_cast<unsigned char>(s[i + 2]);
  const unsigned cp = 0x2000u + ((b1 & 0x3Fu) << 6) + (b2 & 0x3Fu);
  if (b1 == 0x80 && (b2 == 0x8E || b2 == 0x8F || (b2 >= 0xAA && b2 <= 0xAE))) return cp;
  if (b1 == 0x81 && b2 >= 0xA6 && b2 <= 0xA9) return cp;
  return 0;
}

}  // namespace

std::string html_escape(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    // a character reference would still reorder the text (U+202E shows "exe.txt" as
    // "txt.exe"): a bidirectional control is shown by its name instead
    if (const unsigned cp = bidi_control_at(s, i)) {
      static const char* hex = "0123456789ABCDEF";
      out += "[U+";
      for (int shift = 12; shift >= 0; shift -= 4) out += hex[(cp >> shift) & 0xFu];
      out += ']';
      i += 2;
      continue;
    }
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string script_safe_json(std::string_view json) {
  std::string out;
  out.reserve(json.size());
  for (std::size_t i = 0; i < json.size(); ++i) {
    const char c = json[i];
    if (c == '<') {
      out += "\\u003c";
    } else if (c == '>') {
      out += "\\u003e";
    } else if (c == '&') {
      out += "\\u0026";
    } else if (c == '\xE2' && i + 2 < json.size() && json[i + 1] == '\x80' &&
               (json[i + 2] == '\xA8' || json[i + 2] == '\xA9')) {
      // U+2028 LINE SEPARATOR and U+2029 PARAGRAPH SEPARATOR in UTF-8: E2 80 A8 / E2 80 A9
      out += json[i + 2] == '\xA8' ? "\\u2028" : "\\u2029";
      i += 2;
    } else {
      out += c;
    }
  }
  return out;
}

std::string script_safe_js(std::string_view js) {
  const auto starts_with_ci = [&](std::size_t at, std::string_view word) {
    if (at + word.size() > js.size()) return false;
    for (std::size_t k = 0; k < word.size(); ++k)
      if (std::tolower(static_cast<unsigned char>(js[at + k])) != word[k]) return false;
    return true;
  };
  std::string out;
  out.reserve(js.size());
  for (std::size_t i = 0; i < js.size(); ++i) {
    if (js[i] == '<' && starts_with_ci(i, "</script")) {
      out += "<\\/";
      i += 1;  // the '/' is written above; go on after it
    } else if (js[i] == '<' && starts_with_ci(i, "<!--")) {
      out += "<\\!";
      i += 1;
    } else {
      out += js[i];
    }
  }
  return out;
}

}  // namespace offrisk::reports
