// Problem formatting and InputError; see error.hpp.
#include "scenarios/error.hpp"

#include <fmt/format.h>

#include <utility>

namespace offrisk::scenarios {
namespace {

std::string join_problems(const std::vector<Problem>& problems) {
  std::string text;
  for (const Problem& p : problems) {
    if (!text.empty()) text += '\n';
    text += to_string(p);
  }
  return text;
}

// s with its control characters written as escapes (\n, \t, \r, \xNN), so that a file
// name or a string value holding a newline cannot forge a line of the report (issue 18)
std::string printable(const std::string& s) {
  std::string out;
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else if (c == '\r') out += "\\r";
    else if (u < 0x20 || u == 0x7f) out += fmt::format("\\x{:02x}", u);
    else out += c;
  }
  return out;
}

}  // namespace

std::string to_string(const Problem& p) {
  if (p.key.empty()) return fmt::format("{}:{}:{}: {}", printable(p.file), p.line, p.column, printable(p.message));
  return fmt::format("{}:{}:{}: {}: {}", printable(p.file), p.line, p.column, printable(p.key), printable(p.message));
}

InputError::InputError(std::vector<Problem> problems)
    : std::runtime_error(join_problems(problems)), problems_(std::move(problems)) {}

}  // namespace offrisk::scenarios
