// The RFC 4180 field and record formatting of csv.hpp.
#include "reports/csv.hpp"

#include <fmt/format.h>

namespace offrisk::reports {

std::string csv_text(std::string_view s) {
  if (s.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(s);
  std::string out = "\"";
  for (const char ch : s) {
    if (ch == '"') out += '"';
    out += ch;
  }
  return out + "\"";
}

std::string csv_real(double v) { return fmt::format("{:.17g}", v); }

std::string csv_integer(std::int64_t v) { return fmt::format("{}", v); }

std::string csv_record(const std::vector<std::string>& fields) {
  std::string out;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i) out += ',';
    out += fields[i];
  }
  return out + "\r\n";
}

}  // namespace offrisk::reports
