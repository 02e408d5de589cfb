// Stored input files read back; see stored_inputs.hpp.
#include "scenarios/stored_inputs.hpp"

#include <filesystem>
#include <optional>

#include "scenarios/file_kind.hpp"
#include "scenarios/toml_reader.hpp"

namespace offrisk::scenarios {
namespace {

namespace fs = std::filesystem;

std::optional<toml::table> parse_quietly(const InputFile& f) {
  std::vector<Problem> ignored;  // a bad stored file is the loaders' business, not the summary's
  const toml_reader::Document doc(f.path, ignored);
  return toml_reader::parse_string(f.content, doc);
}

std::optional<InputKind> kind_of(const InputFile& f) {
  std::vector<Problem> ignored;
  return input_text_kind(f.content, f.path, ignored);
}

}  // namespace

std::vector<StoredInputSummary> summarize_inputs(const std::vector<InputFile>& inputs) {
  std::vector<StoredInputSummary> out;
  for (const InputFile& f : inputs) {
    StoredInputSummary s;
    s.path = f.path;
    if (const auto kind = kind_of(f)) s.kind = input_kind_name(*kind);
    if (const auto root = parse_quietly(f)) s.name = (*root)["name"].value_or(std::string());
    out.push_back(std::move(s));
  }
  return out;
}

namespace {
const InputFile* the_scenario(const std::vector<InputFile>& inputs) {
  const InputFile* scenario = nullptr;
  for (const InputFile& f : inputs) {
    if (kind_of(f) != InputKind::kScenario) continue;
    if (scenario) return nullptr;  // two scenarios: which one is meant cannot be told
    scenario = &f;
  }
  return scenario;
}
}  // namespace

std::string scenario_kind(const std::vector<InputFile>& inputs) {
  const InputFile* scenario = the_scenario(inputs);
  const auto root = scenario ? parse_quietly(*scenario) : std::nullopt;
  return root ? (*root)["approach"]["kind"].value_or(std::string()) : std::string();
}

const InputFile* scenario_reference(const std::vector<InputFile>& inputs, std::string_view key) {
  const InputFile* scenario = nullptr;
  for (const InputFile& f : inputs) {
    if (kind_of(f) != InputKind::kScenario) continue;
    if (scenario) return nullptr;  // two scenarios: which one is meant cannot be told
    scenario = &f;
  }
  if (!scenario) return nullptr;
  const auto root = parse_quietly(*scenario);
  const std::optional<std::string> named = root ? (*root)[key].value<std::string>() : std::nullopt;
  if (!named) return nullptr;
  const fs::path wanted = (fs::path(scenario->path).parent_path() / *named).lexically_normal();
  for (const InputFile& f : inputs)
    if (fs::path(f.path).lexically_normal() == wanted) return &f;
  return nullptr;
}

}  // namespace offrisk::scenarios
