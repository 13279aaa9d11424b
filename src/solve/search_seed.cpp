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

bool search_seeds(const ground::GroundTask& task, const SolveOptions& options, std::int64_t epsilon_units,
                  const std::atomic<bool>& interrupted, const std::function<bool(SeedSource, TimedPlan)>& take) {
  // The work the searches' share of the limit buys on the reference machine; the clock caps
  // them at twice that share, so a machine up to twice as slow gets the same plans.
  constexpr double kWorkPerSecond = 40e6;
  const double seconds = search_seconds(options);
  bool cut_short = false;
  const SequentialSearchLimits limits{std::min(options.time_limit_seconds, 2 * seconds), options.search_max_states,
                                      &interrupted, static_cast<std::uint64_t>(seconds * kWorkPerSecond), &cut_short,
                                      epsilon_units};
  if (const auto sequence = find_sequential_plan(task, limits)) {
    if (!take(SeedSource::kSequential, earliest_schedule(task, *sequence, epsilon_units))) return cut_short;
  }
  if (interrupted) return cut_short;
  if (std::optional<TimedPlan> woven = find_interleaved_plan(task, epsilon_units, limits)) {
    (void)take(SeedSource::kInterleaved, std::move(*woven));
  }
  return cut_short;
}

}  // namespace dartplan::solve
