// The strict TOML reader every input-file loader of scenarios/ is built on (vessel, tug,
// hawser, facility files, and those to come). Internal to offrisk_scenarios: it exposes
// toml++, which is a PRIVATE dependency of the library, so only scenarios/*.cpp include it.
//
// How a loader reads a file
// -------------------------
//     std::vector<Problem> read_thing(const fs::path& path, Thing& out) {
//       return toml_reader::read_file(path, [&](Section& root) {
//         root.string("name", true);
//         out.length = root.number("length_m", kPositive).value_or(0.0);
//         if (auto s = root.table("engine", true)) {   // [engine]
//           out.rate = s->number("rate_rpm_per_s", kPositive).value_or(0.0) * kRpm;
//           s->finish();                               // unknown keys of [engine]
//         }
//       });                                            // read_file calls root.finish()
//     }
// and then `if (!problems.empty()) throw InputError(std::move(problems));`.
//
// Problems are collected, never thrown one by one. Every accessor of Section records a
// Problem (scenarios/error.hpp) when the key is missing, of the wrong type, out of range
// or badly shaped, and returns std::nullopt; the loader goes on with a placeholder
// (`value_or(0.0)`) so that one run over the file reports every problem in it. The values
// read are only meaningful when the list of problems is empty at the end.
//
// Strictness. A Section remembers every key it was asked for (found or not). finish()
// then reports each key of the table that was never asked for as `unknown key (expected
// one of: <the keys asked for, in asking order>)`. So a loader must ask for every key the
// format allows in the current configuration, before finish(), even those it ignores; a
// key that the format knows but that is not allowed in this configuration is declared
// with forbid(key, why), which reports it, if present, as `not allowed here (why)`.
//
// Positions. line:col are 1-based and come from toml++'s source regions:
//  - a bad value: where the value starts (for an array element, the element);
//  - an unknown key: where the key is;
//  - a missing key or table: the header of the table it is missing from (1:1 for the
//    top level, whose region is the whole file);
//  - a TOML syntax error: where toml++ stopped, with no key;
//  - a file that cannot be read: 0:0, no key (or, for a file referenced from another,
//    the referencing key in the referencing file).
//
// Key paths are dotted from the top of the file: `hull.mmg.N_r`; array elements are
// indexed from 0, `wave_drift.C_X[3]`, `fraction[1][0][2]`; an element of an array of
// tables is `tug[2].name`.
//
// Messages say what is wrong, then "(got X, expected Y)": `out of range (got -75,
// expected > 0)`, `wrong type (got string "x", expected a number)`, `missing required key
// (expected a number > 0)`. X is described by describe() (type and value), Y by a Range or
// the list of choices.
//
// Relative paths in a file (`ocimf_table = "x.toml"`) are resolved against the directory
// of the file that contains them (Document::resolve, Section::path).
//
// Numbers: integers are accepted wherever a number is; NaN and infinities never are.
// Nothing here converts units: the loader multiplies by the engine/units.hpp constant of
// the key's suffix.
//
// Order of the report: read_file() sorts the problems by file (in order of first
// appearance) and then by line and column, so they read top to bottom.
#pragma once
#include <toml++/toml.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "scenarios/error.hpp"

namespace offrisk::scenarios::toml_reader {

constexpr double kInf = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------------------------------
// problems of one file

/// The problems of one input file: its display name, its directory (for relative paths)
/// and the list its problems go to, which may be shared with the documents it references.
/// Cheap to copy; the list must outlive it.
class Document {
 public:
  /// file is displayed as given (path.string()); relative references resolve against
  /// path.parent_path().
  Document(const std::filesystem::path& path, std::vector<Problem>& out)
      : file_(path.string()), directory_(path.parent_path()), out_(&out) {}

  /// Records a problem at the start of `where`, for the dotted key path `key` (may be
  /// empty for a problem that belongs to no key).
  void add(const toml::source_region& where, std::string key, std::string message) const;
  /// Records a problem with no position (0:0) and no key: the file cannot be read.
  void add_unpositioned(std::string message) const;

  const std::string& file() const { return file_; }
  const std::filesystem::path& directory() const { return directory_; }
  std::vector<Problem>& problems() const { return *out_; }

  /// A path written in this file, resolved against its directory (an absolute path stays
  /// as it is), lexically normalised.
  std::filesystem::path resolve(const std::string& relative) const;

 private:
  std::string file_;
  std::filesystem::path directory_;
  std::vector<Problem>* out_;
};

/// What a value is, for "got ..." in messages: `integer 3`, `number -0.5`, `string "x"`
/// (cut at 40 characters), `boolean true`, `array of 4 values`, `table`, `date/time`.
std::string describe(const toml::node& n);

// ---------------------------------------------------------------------------------------
// ranges

/// An interval a number must lie in, with its wording for messages (`> 0`, `>= 0`,
/// `in [0, 1)`, `<= 0`, or the single value when lo == hi).
struct Range {
  double lo = -kInf, hi = kInf;
  bool lo_closed = true, hi_closed = true;

  bool contains(double x) const {
    const bool above = lo_closed ? x >= lo : x > lo;
    const bool below = hi_closed ? x <= hi : x < hi;
    return above && below;
  }
  bool bounded() const { return std::isfinite(lo) || std::isfinite(hi); }
  std::string describe() const;
};

constexpr Range kAny{};                                 // any finite number
constexpr Range kPositive{0.0, kInf, false, true};      // > 0
constexpr Range kNonNegative{0.0, kInf, true, true};    // >= 0
constexpr Range kNonPositive{-kInf, 0.0, true, true};   // <= 0

// The bounds on a run's steps that every file applies (scenarios/README.md, issue 18): a
// step of at least 1 ms and a run of at most a day, so a run is at most 86.4 million steps
// (an approach takes ~12 000 s in steps of 0.5 s); 1e-300 s would never end.
constexpr Range kTimeStep{1e-3, 10.0, true, true};            // time_step_s [s]
constexpr Range kMaxDuration{0.0, 86400.0, false, true};      // max_duration_s [s]

// ---------------------------------------------------------------------------------------
// sections

/// One TOML table being read, with the dotted path it has in the file. Every key asked
/// for (through any accessor below, found or not) becomes a key allowed there; finish()
/// reports the others. Accessors never throw: on a problem they record it in the Document
/// and return std::nullopt (or false).
///
/// A Section refers to its Document and to the parsed table: both must outlive it.
class Section {
 public:
  Section(const Document& doc, const toml::table& table, std::string path)
      : doc_(&doc), table_(&table), path_(std::move(path)) {}

  /// The dotted path of key in this table, e.g. "hull.mmg" + "N_r" -> "hull.mmg.N_r".
  std::string key_path(std::string_view key) const;
  /// The region of the table itself (its header; the whole file for the top level).
  const toml::source_region& where() const { return table_->source(); }
  const Document& doc() const { return *doc_; }

  /// The node at key, or null; registers key as allowed.
  const toml::node* find(std::string_view key);
  /// The node at key, or null, without registering the key.
  const toml::node* peek(std::string_view key) const { return table_->get(key); }
  /// True when the file gives key (registered or not).
  bool has(std::string_view key) const { return table_->contains(key); }

  /// Records a problem at key's value (at the table header when the key is absent).
  void problem_at(std::string_view key, std::string message) const;
  /// Records `missing required key (expected <expected>)` at the table header.
  void missing(std::string_view key, std::string_view expected) const;

  /// A number at key, in r. Missing, not a number, not finite or out of range: a problem
  /// and nullopt.
  std::optional<double> number(std::string_view key, Range r = kAny);
  /// Like number(), but an absent key is nullopt without a problem.
  std::optional<double> optional_number(std::string_view key, Range r = kAny);

  /// An integer at key, >= min, or nullopt without a problem when the key is absent. A
  /// number with a fraction, or any other type, is a problem.
  std::optional<long long> optional_integer(std::string_view key, long long min);

  /// A string at key; nullopt (and a problem when required, or when it is not a string)
  /// if absent or not a string.
  std::optional<std::string> string(std::string_view key, bool required);

  /// One of the listed strings at key (required). Otherwise a problem listing the choices.
  std::optional<std::string> choice(std::string_view key, const std::vector<std::string>& options);
  /// Like choice(), but an absent key is nullopt without a problem.
  std::optional<std::string> optional_choice(std::string_view key,
                                             const std::vector<std::string>& options);

  /// A path at key, resolved against the directory of the file (Document::resolve).
  std::optional<std::filesystem::path> path(std::string_view key, bool required);

  /// The sub-table at key; nullopt (and a problem when required, or when it is not a
  /// table) if absent or not a table.
  std::optional<Section> table(std::string_view key, bool required);

  /// The tables of an array of tables at key (`[[key]]`), each with path `key[i]`. Absent:
  /// an empty vector, and a problem when required. Not an array of tables: a problem and
  /// nullopt.
  std::optional<std::vector<Section>> tables(std::string_view key, bool required);

  /// An array of numbers at key, each in r, with at least min_size values (exactly
  /// exact_size when that is not 0). nullopt and problems if anything is wrong; every bad
  /// element is reported, by its index.
  std::optional<std::vector<double>> numbers(std::string_view key, Range r, std::size_t min_size,
                                             std::size_t exact_size = 0);
  /// Like numbers(), but an absent key is nullopt without a problem.
  std::optional<std::vector<double>> optional_numbers(std::string_view key, Range r,
                                                      std::size_t min_size,
                                                      std::size_t exact_size = 0);

  /// A nested array of numbers at key with exactly the given shape (outermost first:
  /// shape {2, 3} is `[[a, b, c], [d, e, f]]`), each in r, returned flattened in row-major
  /// order (the last index varies fastest). The shape usually comes from the lengths of
  /// the axis arrays; `what` names them for messages, one per level (e.g. {"speed_knots",
  /// "direction_deg"}). Each level with a wrong length is a problem at that array:
  /// `wrong number of values (got 2, expected 3, as many as direction_deg)`.
  std::optional<std::vector<double>> number_grid(std::string_view key,
                                                 const std::vector<std::size_t>& shape,
                                                 const std::vector<std::string>& what, Range r);

  /// Registers key as known here but not allowed in this configuration; reports it as
  /// `not allowed here (<why>)` when the file gives it.
  void forbid(std::string_view key, std::string_view why);

  /// Reports every key of the table that was neither asked for nor forbidden, as
  /// `unknown key (expected one of: ...)`. Call once, after the last accessor.
  void finish() const;

 private:
  std::optional<double> checked_number(const toml::node& n, const std::string& path,
                                       Range r) const;
  std::optional<std::vector<double>> checked_numbers(const toml::node& n, const std::string& path,
                                                     Range r, std::size_t min_size,
                                                     std::size_t exact_size) const;
  bool read_grid(const toml::node& n, const std::string& path, const std::vector<std::size_t>& shape,
                 const std::vector<std::string>& what, std::size_t level, Range r,
                 std::vector<double>& out) const;

  const Document* doc_;
  const toml::table* table_;
  std::string path_;
  std::vector<std::string> allowed_;
  std::vector<std::string> forbidden_;
};

// ---------------------------------------------------------------------------------------
// checks over several keys or values

/// Checks lo < hi for two keys of one section, where either value may be a default;
/// lo_value and hi_value are the values in force, lo and hi what the file gave (nullopt
/// when absent or bad). The problem goes to whichever key the file gave (hi first), so it
/// points at a line the user wrote: `out of order (got 1, expected > s.lo_key = 2)`.
void check_increasing(const Section& s, std::string_view lo_key, std::optional<double> lo,
                      std::string_view hi_key, std::optional<double> hi, double lo_value,
                      double hi_value);

/// Checks that values (read from the array at key of s) are strictly increasing, or
/// strictly decreasing when descending. Reports the first offending element only, as
/// `key[i]: not strictly increasing (got 5 after 10, expected > 10)`, and returns false.
bool check_strictly_monotonic(const Section& s, std::string_view key,
                              const std::vector<double>& values, bool descending = false);

/// Checks that the array at value_key has as many values as the one at axis_key; if not,
/// `wrong number of values (got 3, expected 4, as many as axis_key)` at value_key.
bool check_same_length(const Section& s, std::string_view axis_key, std::size_t axis_size,
                       std::string_view value_key, std::size_t value_size);

// ---------------------------------------------------------------------------------------
// files

/// The largest input file read [bytes]: 64 MiB, a thousand times the largest bundled one
/// (issue 18: /dev/zero must not be read until memory runs out).
constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t{64} << 20;

/// Parses the TOML file at path. Only a regular file of at most kMaxInputFileBytes is
/// read (a FIFO, a device or a directory is `cannot open (not a regular file ...)`, before
/// it is opened), and its nesting is checked first (parse_string). On failure records the problem and returns nullopt:
/// `cannot open (<reason>)` at 0:0 in doc, or, when referenced_from is given, `cannot open
/// "<file>" (<reason>)` at reference_key of the referencing section; `TOML syntax error:
/// <description>` at the parser's position.
std::optional<toml::table> parse_file(const std::filesystem::path& path, const Document& doc,
                                      const Section* referenced_from = nullptr,
                                      std::string_view reference_key = {});

/// Parses TOML text that stands for the file of doc (e.g. an input file kept verbatim in a
/// store): positions and the display name are those of that file. Text nested deeper than
/// 64 levels (brackets and braces, or non-numeric dots on one line: headers and dotted
/// keys) is refused before toml++ sees it, `nested too deep (...)` at the character where
/// the limit is passed: toml++ recurses per level and would overflow the stack. So is a
/// non-ASCII character outside strings and comments, which TOML allows nowhere else and on
/// which toml++ 3.3 reaches undefined behaviour (`TOML syntax error: a non-ASCII character
/// outside a string or a comment (got U+XXXX, ...)`). On a syntax error
/// records `TOML syntax error: <description>` at the parser's position and returns nullopt.
std::optional<toml::table> parse_string(std::string_view text, const Document& doc);

/// Groups problems by file (in order of first appearance) and sorts each group by line
/// and column (stable: problems at one position keep the order they were found in).
void sort_problems(std::vector<Problem>& problems);

/// Reads one file: parses it, calls read(root) with its top-level Section (path ""), then
/// root.finish(), and returns every problem found, sorted (sort_problems). When the file
/// cannot be read or parsed, read is not called. read may open referenced files with
/// parse_file and a Document of their own that shares root.doc().problems().
template <class Read>
std::vector<Problem> read_file(const std::filesystem::path& path, Read&& read) {
  std::vector<Problem> problems;
  const Document doc(path, problems);
  const std::optional<toml::table> parsed = parse_file(path, doc);
  if (!parsed) return problems;
  Section root(doc, *parsed, "");
  read(root);
  root.finish();
  sort_problems(problems);
  return problems;
}

/// As read_file(), for the text of the file at path rather than the file itself (an input
/// file kept verbatim in a store): problems name path, with their line and column in text.
template <class Read>
std::vector<Problem> read_string(const std::filesystem::path& path, std::string_view text, Read&& read) {
  std::vector<Problem> problems;
  const Document doc(path, problems);
  const std::optional<toml::table> parsed = parse_string(text, doc);
  if (!parsed) return problems;
  Section root(doc, *parsed, "");
  read(root);
  root.finish();
  sort_problems(problems);
  return problems;
}

/// Loads the file named (relative path) at key of s with its own loader, which throws
/// InputError; its problems join this file's report (they name their own file). nullopt
/// when the key is absent (a problem if required) or the file has problems.
template <class Load>
auto referenced(Section& s, std::string_view key, bool required, Load&& load)
    -> std::optional<decltype(load(std::filesystem::path()))> {
  const auto p = s.path(key, required);
  if (!p) return std::nullopt;
  try {
    return load(*p);
  } catch (const InputError& e) {
    auto& all = s.doc().problems();
    all.insert(all.end(), e.problems().begin(), e.problems().end());
    return std::nullopt;
  }
}


}  // namespace offrisk::scenarios::toml_reader
