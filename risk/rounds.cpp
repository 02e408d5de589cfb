// P by refinement round; see rounds.hpp.
#include "risk/rounds.hpp"

#include <cmath>
#include <limits>

namespace offrisk::risk {

std::optional<double> relative_change(const std::optional<double>& previous, const std::optional<double>& current) {
  if (!previous || !current) return std::nullopt;
  const double change = std::abs(*current - *previous);
  if (change == 0.0) return 0.0;
  if (*current == 0.0) return std::numeric_limits<double>::infinity();
  return change / std::abs(*current);
}

void fill_relative_changes(std::vector<RoundRecord>& rounds) {
  for (std::size_t i = 0; i < rounds.size(); ++i)
    rounds[i].relative_change =
        i == 0 ? std::nullopt : relative_change(rounds[i - 1].probability_per_approach, rounds[i].probability_per_approach);
}

bool converged(const std::vector<RoundRecord>& rounds, double tolerance, int consecutive) {
  if (consecutive < 1 || rounds.size() < static_cast<std::size_t>(consecutive)) return false;
  for (std::size_t i = rounds.size() - static_cast<std::size_t>(consecutive); i < rounds.size(); ++i) {
    const RoundRecord& r = rounds[i];
    if (r.round < 2 || !r.relative_change || !(*r.relative_change < tolerance)) return false;
  }
  return true;
}

}  // namespace offrisk::risk
