// The input files a store keeps verbatim (table `input_file`, docs/store.md §4), read back
// without the files on disk: what each one is, and which of them the campaign's scenario
// names as its vessel, facility or hawser. For `offrisk report`, which draws the facility
// and names the vessel from the store alone.
//
// A campaign's inputs hold exactly one scenario file (scenarios/campaign_file.cpp); the
// files it names are stored under the path the scenario gives, joined to the scenario's
// directory. Paths are compared lexically normalised (`a/b/../c` equals `a/c`), as they
// were never touched on disk.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "scenarios/campaign_file.hpp"

namespace offrisk::scenarios {

/// What the report says of one stored input file.
struct StoredInputSummary {
  std::string path;  ///< as stored
  std::string kind;  ///< input_kind_name() by the rule of file_kind.hpp; empty when it cannot be told
  std::string name;  ///< the file's top-level `name` string; empty when it has none
};

/// One summary per input, in the order given. Never throws on a bad file (a file that does
/// not parse has an empty kind and name).
std::vector<StoredInputSummary> summarize_inputs(const std::vector<InputFile>& inputs);

/// The stored file named at key ("vessel", "facility", "hawser") by the one scenario file
/// among inputs, or nullptr when there is no single scenario file, it does not name key,
/// or the file it names is not among inputs.
const InputFile* scenario_reference(const std::vector<InputFile>& inputs, std::string_view key);

/// The `[approach] kind` ("approach" or "departure") of the one scenario file among inputs;
/// empty when there is no single scenario file or it gives no kind.
std::string scenario_kind(const std::vector<InputFile>& inputs);

}  // namespace offrisk::scenarios
