#pragma once

// The sequential search's plan as the planner's first answer: searched within its share of the
// time limit, each action then moved as early as the order allows.

#include <atomic>
#include <cstdint>
#include <optional>

#include "dartplan/ground/ground_task.hpp"
#include "dartplan/solve/solve_options.hpp"
#include "dartplan/solve/timed_plan.hpp"

namespace dartplan::solve {

// The search's time: SolveOptions::search_share of the limit, at least a quarter of it up to
// 5 s, at most 30 s.
double search_seconds(const SolveOptions& options);

std::optional<TimedPlan> search_seed(const ground::GroundTask& task, const SolveOptions& options,
                                     std::int64_t epsilon_units, const std::atomic<bool>& interrupted);

}  // namespace dartplan::solve
