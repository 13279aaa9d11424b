#include "search_seed.hpp"

#include <algorithm>

#include "dartplan/solve/sequential_search.hpp"

namespace dartplan::solve {

double search_seconds(const SolveOptions& options) {
  constexpr double kShortLimitShare = 0.25;
  constexpr double kShortLimitSeconds = 5;
  constexpr double kMaxSeconds = 30;
  const double limit = options.time_limit_seconds;
  return std::min(kMaxSeconds, std::max(limit * options.search_share, std::min(limit * kShortLimitShare, kShortLimitSeconds)));
}

std::optional<TimedPlan> search_seed(const ground::GroundTask& task, const SolveOptions& options,
                                     std::int64_t epsilon_units, const std::atomic<bool>& interrupted) {
  const SequentialSearchLimits limits{search_seconds(options), options.search_max_states, &interrupted};
  const std::optional<std::vector<ground::ActionId>> actions = find_sequential_plan(task, limits);
  if (!actions) return std::nullopt;
  return earliest_schedule(task, *actions, epsilon_units);
}

}  // namespace dartplan::solve
