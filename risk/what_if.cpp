// What-if overrides and sweeps of what_if.hpp: parsing, application with the sum checks.
#include "risk/what_if.hpp"

#include <charconv>
#include <cmath>
#include <map>
#include <set>
#include <tuple>
#include <utility>

#include <fmt/format.h>

namespace offrisk::risk {

namespace {

using Target = Override::Target;

// a whole-string decimal number (locale-independent), or false
bool parse_number(std::string_view s, double& out) {
  if (s.empty()) return false;
  if (s.front() == '+') s.remove_prefix(1);  // from_chars refuses a leading '+'
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size();
}

bool parse_index(std::string_view s, int& out) {
  if (s.empty()) return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size() && out >= 0;
}

double parse_probability(std::string_view text, std::string_view value) {
  double p = 0.0;
  if (!parse_number(value, p) || !std::isfinite(p))
    throw OverrideError(fmt::format("{}: not a number (got '{}', expected a probability in [0, 1])", text, value));
  if (p < 0.0 || p > 1.0)
    throw OverrideError(fmt::format("{}: the probability must be in [0, 1] (got {})", text, value));
  return p;
}

// "NAME[K]" -> K, with NAME checked
bool parse_indexed(std::string_view s, std::string_view name, int& index) {
  if (s.size() < name.size() + 3 || s.substr(0, name.size()) != name || s[name.size()] != '[' || s.back() != ']')
    return false;
  return parse_index(s.substr(name.size() + 1, s.size() - name.size() - 2), index);
}

// the path part of an override, its probability left to the caller
Override parse_path(std::string_view text, std::string_view path) {
  constexpr std::string_view kPaths =
      "expected failure.TYPE, failure.TYPE.position[K], climate.wind[K], climate.waves[K] or climate.current[K]";
  Override o;
  o.path = std::string(path);
  if (path.substr(0, 8) == "failure.") {
    std::string_view rest = path.substr(8);
    std::string_view name = rest;
    const std::size_t dot = rest.find('.');
    if (dot != std::string_view::npos) {
      name = rest.substr(0, dot);
      if (!parse_indexed(rest.substr(dot + 1), "position", o.index))
        throw OverrideError(fmt::format("{}: unknown path (got '{}', {})", text, path, kPaths));
      o.target = Target::kPosition;
    }
    const auto type = engine::failure_from_name(name);
    if (!type || *type == engine::FailureType::kNone)
      throw OverrideError(fmt::format("{}: unknown failure type (got '{}', expected one of {})", text, name,
                                      engine::failure_names()));
    o.failure = *type;
    return o;
  }
  if (path.substr(0, 8) == "climate.") {
    const std::string_view rest = path.substr(8);
    if (parse_indexed(rest, "wind", o.index)) o.target = Target::kWindSector;
    else if (parse_indexed(rest, "waves", o.index)) o.target = Target::kWaveSector;
    else if (parse_indexed(rest, "current", o.index)) o.target = Target::kCurrentSector;
    else throw OverrideError(fmt::format("{}: unknown path (got '{}', {})", text, path, kPaths));
    return o;
  }
  throw OverrideError(fmt::format("{}: unknown path (got '{}', {})", text, path, kPaths));
}

std::pair<std::string_view, std::string_view> split_assignment(std::string_view text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string_view::npos)
    throw OverrideError(fmt::format("{}: expected PATH=VALUE (got no '=')", text));
  return {text.substr(0, eq), text.substr(eq + 1)};
}

using Key = std::tuple<int, int, int>;  // target, failure, index: what "the same path" means
Key key_of(const Override& o) {
  return {static_cast<int>(o.target), static_cast<int>(o.failure), o.index};
}

std::string known_failures(const RiskTable& t) {
  std::string s;
  for (const RiskFailure& f : t.failures) s += (s.empty() ? "" : ", ") + std::string(engine::failure_name(f.type));
  return s.empty() ? "none" : s;
}

std::size_t failure_index(const RiskTable& t, const Override& o) {
  for (std::size_t f = 0; f < t.failures.size(); ++f)
    if (t.failures[f].type == o.failure) return f;
  throw OverrideError(fmt::format("{}: the store has no failure type '{}' (its types: {})", o.path,
                                  engine::failure_name(o.failure), known_failures(t)));
}

// The new values of one group (positions of a failure, or sectors of a component) from
// the stored values and the ones set, with the sum check and the optional renormalisation.
// stored and set are keyed by index; the result has the keys of stored.
std::map<int, double> resolve_group(const std::string& group, const std::string& what,
                                    const std::map<int, double>& stored, const std::map<int, double>& set,
                                    bool renormalise) {
  std::map<int, double> value = stored;
  double set_sum = 0.0, others = 0.0;
  for (const auto& [k, p] : set) {
    value[k] = p;
    set_sum += p;
  }
  for (const auto& [k, p] : stored)
    if (!set.count(k)) others += p;
  const double sum = set_sum + others;
  if (std::abs(sum - 1.0) <= kSumTolerance) return value;
  if (!renormalise)
    throw OverrideError(fmt::format("{}: the {} probabilities do not sum to 1 (got {}, expected 1; --renormalise "
                                    "scales the ones not set)",
                                    group, what, sum));
  if (set_sum > 1.0 + kSumTolerance || (others <= 0.0 && set_sum < 1.0 - kSumTolerance))
    throw OverrideError(fmt::format("{}: cannot renormalise: the {} probabilities set sum to {} and the others "
                                    "to {} (expected the ones set <= 1 and the others > 0)",
                                    group, what, set_sum, others));
  const double factor = others > 0.0 ? std::max(0.0, 1.0 - set_sum) / others : 0.0;
  for (auto& [k, p] : value)
    if (!set.count(k)) p *= factor;
  return value;
}

// the component's sector index of a cell
int sector_of(const RiskCell& c, Target t) {
  return t == Target::kWindSector ? c.wind_sector : t == Target::kWaveSector ? c.wave_sector : c.current_sector;
}

const char* component_name(Target t) {
  return t == Target::kWindSector ? "climate.wind" : t == Target::kWaveSector ? "climate.waves" : "climate.current";
}

void apply_sectors(RiskTable& t, Target component, const std::map<int, double>& set,
                   const std::map<int, std::string>& paths, bool renormalise) {
  // the marginals m_K over the leaf cells
  std::map<int, double> stored;
  for (const RiskCell& c : t.cells)
    if (c.leaf) stored[sector_of(c, component)] += c.probability;
  for (const auto& [k, p] : set)
    if (!stored.count(k))
      throw OverrideError(fmt::format("{}: the store has no sector {} (got {}, expected 0..{})", paths.at(k), k, k,
                                      stored.empty() ? 0 : stored.rbegin()->first));
  const std::map<int, double> value = resolve_group(component_name(component), "sector", stored, set, renormalise);

  std::map<int, double> factor;
  for (const auto& [k, m] : stored) {
    const double p = value.at(k);
    if (m > 0.0) factor[k] = p / m;
    else if (p > 0.0)
      throw OverrideError(fmt::format("{}: the sector has probability 0 in the store, so its cells cannot be "
                                      "rescaled (got {}, expected 0)",
                                      paths.count(k) ? paths.at(k) : component_name(component), p));
    else factor[k] = 1.0;
  }
  for (RiskCell& c : t.cells) {
    const auto it = factor.find(sector_of(c, component));
    if (it != factor.end()) c.probability *= it->second;  // non-leaf cells too: parents stay the sum of their children
  }
}

}  // namespace

Override parse_override(std::string_view text) {
  const auto [path, value] = split_assignment(text);
  Override o = parse_path(text, path);
  o.probability = parse_probability(text, value);
  return o;
}

void apply_overrides(RiskTable& t, const std::vector<Override>& overrides, const OverrideOptions& o) {
  // the same path twice is a mistake, not a rule to pick one
  std::set<Key> seen;
  for (const Override& v : overrides)
    if (!seen.insert(key_of(v)).second) throw OverrideError(fmt::format("{}: set twice", v.path));

  // failure probabilities: direct
  bool failures_set = false;
  std::map<std::size_t, std::map<int, double>> positions_set;
  std::map<std::size_t, std::map<int, std::string>> position_paths;
  std::map<Target, std::map<int, double>> sectors_set;
  std::map<Target, std::map<int, std::string>> sector_paths;
  for (const Override& v : overrides) {
    switch (v.target) {
      case Target::kFailure:
        t.failures[failure_index(t, v)].probability = v.probability;
        failures_set = true;
        break;
      case Target::kPosition: {
        const std::size_t f = failure_index(t, v);
        const std::size_t n = t.failures[f].position_probability.size();
        if (n == 0)
          throw OverrideError(fmt::format("{}: failure type '{}' has no positions in the store", v.path,
                                          engine::failure_name(v.failure)));
        if (static_cast<std::size_t>(v.index) >= n)
          throw OverrideError(fmt::format("{}: no such position (got {}, expected 0..{})", v.path, v.index, n - 1));
        positions_set[f][v.index] = v.probability;
        position_paths[f][v.index] = v.path;
        break;
      }
      default:
        sectors_set[v.target][v.index] = v.probability;
        sector_paths[v.target][v.index] = v.path;
    }
  }

  if (failures_set) {
    double sum = 0.0;
    for (const RiskFailure& f : t.failures) sum += f.probability;
    if (sum > 1.0 + kSumTolerance)
      throw OverrideError(fmt::format("failure: the failure probabilities sum to more than 1 (got {}, expected "
                                      "<= 1: the reference run carries 1 - their sum)",
                                      sum));
  }

  // positions: p_k|f of each failure's campaign positions must still sum to 1; a position
  // a refinement round added (refine.hpp) follows its campaign position by the same factor
  for (const auto& [f, set] : positions_set) {
    RiskFailure& rf = t.failures[f];
    const auto root_of = [&](std::size_t k) {
      while (k < rf.position_parent.size() && rf.position_parent[k] >= 0) k = static_cast<std::size_t>(rf.position_parent[k]);
      return k;
    };
    std::map<int, double> stored;
    for (std::size_t k = 0; k < rf.position_probability.size(); ++k)
      if (root_of(k) == k) stored[static_cast<int>(k)] = rf.position_probability[k];
    for (const auto& [k, p] : set)
      if (!stored.count(k))
        throw OverrideError(fmt::format("{}: position {} was added by refinement (it refines position {}); set the "
                                        "campaign position instead",
                                        position_paths[f][k], k, root_of(static_cast<std::size_t>(k))));
    const std::string group = fmt::format("failure.{}.position", engine::failure_name(rf.type));
    const std::map<int, double> value = resolve_group(group, "position", stored, set, o.renormalise);
    const std::vector<double> before = rf.position_probability;
    for (std::size_t k = 0; k < rf.position_probability.size(); ++k) {
      const std::size_t root = root_of(k);
      const double now = value.at(static_cast<int>(root)), was = before[root];
      if (root == k) {
        rf.position_probability[k] = now;
      } else if (was > 0.0) {
        rf.position_probability[k] = before[k] * (now / was);
      } else if (now > 0.0) {
        throw OverrideError(fmt::format("{}: the position has probability 0 in the store and was refined, so its "
                                        "refined positions cannot be rescaled (got {}, expected 0)",
                                        group, now));
      }
    }
  }

  // sectors, component by component in a fixed order (wind, waves, current)
  for (const auto& [component, set] : sectors_set)
    apply_sectors(t, component, set, sector_paths[component], o.renormalise);
}

Sweep parse_sweep(std::string_view text) {
  const auto [path, value] = split_assignment(text);
  Sweep s;
  s.target = parse_path(text, path);
  const std::size_t c1 = value.find(':');
  const std::size_t c2 = c1 == std::string_view::npos ? c1 : value.find(':', c1 + 1);
  if (c2 == std::string_view::npos)
    throw OverrideError(fmt::format("{}: expected PATH=FROM:TO:N (got '{}')", text, value));
  s.from = parse_probability(text, value.substr(0, c1));
  s.to = parse_probability(text, value.substr(c1 + 1, c2 - c1 - 1));
  const std::string_view n = value.substr(c2 + 1);
  if (!parse_index(n, s.points) || s.points < 2 || s.points > 100000)
    throw OverrideError(fmt::format("{}: the number of points must be an integer in [2, 100000] (got '{}')", text, n));
  return s;
}

double sweep_value(const Sweep& s, int i) noexcept {
  if (i >= s.points - 1) return s.to;
  return s.from + (s.to - s.from) * static_cast<double>(i) / static_cast<double>(s.points - 1);
}

std::vector<SweepPoint> sweep(const RiskTable& t, const std::vector<Override>& fixed, const Sweep& s,
                              const QueryOptions& q, const OverrideOptions& o) {
  for (const Override& v : fixed)
    if (key_of(v) == key_of(s.target))
      throw OverrideError(fmt::format("{}: both swept and set", s.target.path));
  std::vector<Override> all = fixed;
  all.push_back(s.target);

  // one copy of the Cases; the small tables are restored before each point
  RiskTable work = t;
  std::vector<SweepPoint> out;
  out.reserve(static_cast<std::size_t>(s.points));
  for (int i = 0; i < s.points; ++i) {
    work.cells = t.cells;
    work.failures = t.failures;
    all.back().probability = sweep_value(s, i);
    apply_overrides(work, all, o);
    const RiskResult r = evaluate(work, q);
    out.push_back({all.back().probability, r.probability_per_approach, r.frequency_per_year, r.unassessed_probability});
  }
  return out;
}

}  // namespace offrisk::risk
