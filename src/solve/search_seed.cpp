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

const char* to_string(SeedSource source) {
  switch (source) {
    case SeedSource::kSequential: return "sequential search";
    case SeedSource::kInterleaved: return "interleaving search";
    case SeedSource::kNeighbourhoodRepair: return "large-neighbourhood search (repair)";
    case SeedSource::kNeighbourhoodSolver: return "large-neighbourhood search (Z3)";
  }
  return "search";
}

void search_seeds(const ground::GroundTask& task, const SolveOptions& options, std::int64_t epsilon_units,
                  const std::atomic<bool>& interrupted, const std::function<bool(SeedSource, TimedPlan)>& take) {
  const SequentialSearchLimits limits{search_seconds(options), options.search_max_states, &interrupted};
  if (const auto actions = find_sequential_plan(task, limits)) {
    if (!take(SeedSource::kSequential, earliest_schedule(task, *actions, epsilon_units))) return;
  }
  if (interrupted) return;
  if (std::optional<TimedPlan> woven = find_interleaved_plan(task, epsilon_units, limits)) {
    (void)take(SeedSource::kInterleaved, std::move(*woven));
  }
}

}  // namespace dartplan::solve
