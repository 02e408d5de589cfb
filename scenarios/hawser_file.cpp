// Hawser files (TOML) to engine::Hawser; see hawser_file.hpp and scenarios/README.md.
#include "scenarios/hawser_file.hpp"

#include <fmt/format.h>

#include <optional>
#include <string>
#include <utility>

#include "engine/units.hpp"
#include "scenarios/toml_reader.hpp"

namespace offrisk::scenarios {
namespace {

namespace fs = std::filesystem;
namespace eng = offrisk::engine;
using namespace toml_reader;  // Section, Range, kPositive, ...: the vocabulary of a loader

/// [load_elongation]: strain from 0 strictly increasing, tension from 0 non-decreasing.
void read_load_elongation(Section& root, eng::Hawser& h) {
  auto s = root.table("load_elongation", true);
  if (!s) return;
  const auto strain = s->numbers("strain", kNonNegative, 2);
  const auto tension = s->numbers("tension_kN", kNonNegative, 2);
  bool ok = strain && tension;

  // the curve starts at the unstretched length with no tension
  if (strain && (*strain)[0] != 0.0) {
    s->doc().add(s->peek("strain")->as_array()->get(0)->source(), s->key_path("strain[0]"),
                 fmt::format("out of range (got {}, expected 0: the curve starts at the "
                             "unstretched length)", (*strain)[0]));
    ok = false;
  }
  if (tension && (*tension)[0] != 0.0) {
    s->doc().add(s->peek("tension_kN")->as_array()->get(0)->source(), s->key_path("tension_kN[0]"),
                 fmt::format("out of range (got {}, expected 0: no tension at zero strain)",
                             (*tension)[0]));
    ok = false;
  }
  if (strain) ok = check_strictly_monotonic(*s, "strain", *strain) && ok;
  if (tension) {
    // non-decreasing: a rope does not pull less when stretched more (first offender only)
    const std::vector<double>& t = *tension;
    for (std::size_t i = 1; i < t.size(); ++i) {
      if (t[i] >= t[i - 1]) continue;
      s->doc().add(s->peek("tension_kN")->as_array()->get(i)->source(),
                   fmt::format("{}[{}]", s->key_path("tension_kN"), i),
                   fmt::format("decreasing (got {} after {}, expected >= {})", t[i], t[i - 1], t[i - 1]));
      ok = false;
      break;
    }
    if (t.back() <= 0.0) {
      s->problem_at("tension_kN", "no tension anywhere (got all zero, expected a last value > 0)");
      ok = false;
    }
  }
  if (strain && tension) ok = check_same_length(*s, "strain", strain->size(), "tension_kN", tension->size()) && ok;
  s->finish();
  if (!ok) return;

  h.tension.x = *strain;
  h.tension.y.clear();
  for (double t : *tension) h.tension.y.push_back(t * eng::kKiloNewton);
}

/// Reads the hawser file into h; returns every problem found.
std::vector<Problem> read_hawser(const fs::path& path, eng::Hawser& h) {
  return read_file(path, [&](Section& root) {
    root.string("name", true);
    root.string("description", false);
    h.length = root.number("length_m", kPositive).value_or(0.0);
    h.breaking_load = root.number("breaking_load_kN", kPositive).value_or(0.0) * eng::kKiloNewton;
    if (const auto f = root.optional_number("working_limit_fraction", Range{0.0, 1.0, false, true})) {
      h.working_limit = *f * h.breaking_load;
    }
    read_load_elongation(root, h);
  });
}

}  // namespace

engine::Hawser load_hawser(const std::filesystem::path& path) {
  engine::Hawser h;
  std::vector<Problem> problems = read_hawser(path, h);
  if (!problems.empty()) throw InputError(std::move(problems));
  return h;
}

std::vector<Problem> check_hawser_file(const std::filesystem::path& path) {
  engine::Hawser h;
  return read_hawser(path, h);
}

}  // namespace offrisk::scenarios
