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
  const std::optional<SequentialPlan> sequence = find_sequential_plan(task, limits);
  if (sequence && !take(SeedSource::kSequential, earliest_schedule(task, *sequence, epsilon_units))) return cut_short;
  if (interrupted) return cut_short;
  // Without a plan yet, the interleaving search is the way to one on a large network: the
  // first horizon's formula finds none in the time left there, and large-neighbourhood search
  // has nothing to improve (16 loops x 64 trains: the sequential search runs into its cap, the
  // weave's first order takes 8-40 s). It may then take up to half the limit; each better
  // plan is taken as soon as it exists.
  constexpr double kWithoutPlanShare = 0.5;
  SequentialSearchLimits weave = limits;
  if (!sequence) weave.seconds = std::max(weave.seconds, kWithoutPlanShare * options.time_limit_seconds);
  (void)find_interleaved_plan(task, epsilon_units, weave,
                              [&](const TimedPlan& plan) { return take(SeedSource::kInterleaved, plan); });
  return cut_short;
}

}  // namespace dartplan::solve
