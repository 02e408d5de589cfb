// Escaping for the HTML report; see html_escape.hpp.
#include "reports/html_escape.hpp"

#include <cctype>

namespace offrisk::reports {

std::string html_escape(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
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
