// Escaping for the HTML report (html_report.hpp): every string that did not come from this
// program's own source goes through one of these before it enters the page, so that a
// hostile name in an input file (`<script>alert(1)</script>`) shows as text and runs
// nothing. Three contexts, three functions:
//   - HTML text and attribute values: html_escape;
//   - JSON placed inside a <script> element: script_safe_json. The HTML parser ends a
//     script at the first `</script` whatever the JSON means, and `<!--` changes how it
//     reads on; JSON can say every character as \uXXXX, so `<`, `>` and `&` are written so
//     and never appear raw. U+2028 and U+2029 are escaped too: they end a line in older
//     JavaScript, which matters if the JSON is ever read as code;
//   - JavaScript source inlined in a <script> element (the charting libraries):
//     script_safe_js, which cannot re-encode code, so it rewrites only the two sequences
//     the HTML parser reacts to, `</script` -> `<\/script` and `<!--` -> `<\!--`: inside a
//     JavaScript string or regular expression `\/` is `/` and `\!` is `!`, which is where
//     minified libraries hold such text.
#pragma once
#include <string>
#include <string_view>

namespace offrisk::reports {

/// s with `&`, `<`, `>`, `"` and `'` as character references: safe as HTML text and as a
/// quoted attribute value.
std::string html_escape(std::string_view s);

/// json (valid JSON text) with every `<`, `>`, `&`, U+2028 and U+2029 written as a \uXXXX
/// escape; the same JSON value, safe inside <script>. These characters can only occur
/// inside JSON strings, where the escape means the character itself.
std::string script_safe_json(std::string_view json);

/// js with every `</script` (any case) written `<\/script` and every `<!--` written
/// `<\!--`, so that the HTML parser reads the whole of it as one script.
std::string script_safe_js(std::string_view js);

}  // namespace offrisk::reports
