#pragma once

// The searches' plans as the planner's first answers, before any formula: the sequential
// search's (one action at a time, then each moved as early as the order allows) and, where the
// goal falls into groups by object, the interleaving search's (groups woven into one timeline,
// trains passing at loops), the two at once on two threads. The sequential search gets the work
// that SolveOptions::search_share of the time limit (at least a quarter of it up to 5 s, at most
// 30 s) buys on the reference machine and twice that time as a cap; the interleaving search its
// expansion limits and up to half the time limit.

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>

#include "dartplan/ground/ground_task.hpp"
#include "dartplan/solve/solve_options.hpp"
#include "dartplan/solve/timed_plan.hpp"

namespace dartplan::solve {

double search_seconds(const SolveOptions& options);

enum class SeedSource { kSequential, kInterleaved, kNeighbourhoodRepair, kNeighbourhoodSolver };
const char* to_string(SeedSource source);

// Runs the searches within `seconds_left` (the planner's time left), handing each plan found to
// `take` (which may validate and keep it; one call at a time) as soon as it exists; both stop
// when `take` returns false (the plan is good enough) or `interrupted` is set. Their
// budget is work (sequential_search.hpp), the time only a cap: true if the cap struck, so that
// the plans may differ on a slower machine.
bool search_seeds(const ground::GroundTask& task, const SolveOptions& options, std::int64_t epsilon_units,
                  double seconds_left, const std::atomic<bool>& interrupted,
                  const std::function<bool(SeedSource, TimedPlan)>& take);

}  // namespace dartplan::solve
