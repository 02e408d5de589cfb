// Problems found in user input files and the exception that carries them.
//
// Every problem is reported in the compiler-style form
//     file:line:col: key: what is wrong (got X, expected Y)
// where file is the path as the user gave it (or as resolved from a referencing file),
// line and col are 1-based positions from the TOML parser (0:0 when the file could not be
// read at all, so there is no position), and key is the dotted path of the offending key,
// e.g. `rudder.area_m2` or `wave_drift.C_X[3]`. When no key applies (a TOML syntax error,
// an unreadable file) the `key: ` part is left out. Loaders collect every problem of a
// file first and then throw one InputError (docs/architecture.md §6: validate once, report all).
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

namespace offrisk::scenarios {

/// One problem in one input file.
struct Problem {
  std::string file;     ///< path of the file the problem is in, as given or resolved
  int line = 0;         ///< 1-based line; 0 when there is no position (unreadable file)
  int column = 0;       ///< 1-based column; 0 when there is no position
  std::string key;      ///< dotted key path, e.g. "particulars.length_pp_m"; may be empty
  std::string message;  ///< what is wrong, with "(got X, expected Y)" where it applies
};

/// The one-line form `file:line:col: key: message` (without `key: ` when key is empty).
std::string to_string(const Problem& p);

/// Bad user input: one or more problems in an input file. what() lists every problem,
/// one per line in to_string() form, in the order they were found (file order).
class InputError : public std::runtime_error {
 public:
  /// Precondition: problems is not empty.
  explicit InputError(std::vector<Problem> problems);

  const std::vector<Problem>& problems() const noexcept { return problems_; }

 private:
  std::vector<Problem> problems_;
};

}  // namespace offrisk::scenarios
