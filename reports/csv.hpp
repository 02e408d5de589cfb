// CSV fields and records after RFC 4180: a field is quoted when it holds a comma, a double
// quote, CR or LF (inner quotes doubled); records end with CRLF. Numbers are
// locale-independent; a double has 17 significant digits, so it reads back bit-exactly.
// Used by `offrisk export` (every table of a store) and any other CSV of the program.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace offrisk::reports {

/// A text field, quoted when RFC 4180 requires it.
std::string csv_text(std::string_view s);
/// A double with 17 significant digits ("0.10000000000000001"); "inf", "-inf", "nan" for
/// the non-finite.
std::string csv_real(double v);
/// An integer.
std::string csv_integer(std::int64_t v);
/// The fields (already formatted) joined by commas, with the CRLF that ends a record.
std::string csv_record(const std::vector<std::string>& fields);

}  // namespace offrisk::reports
