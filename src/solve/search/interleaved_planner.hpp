#pragma once

// Prioritized planning of goal groups into one timeline: each group (a train's goals, say) in
// turn plans its own actions around the fixed, timed happenings of the groups before it
// (timed_group_search.hpp), so that trains meet and pass at loops instead of running one after
// another. A group uses the actions about its own object and those about no group's object
// (turnouts, rescue engines); objects not planned yet stay where they are.

#include <atomic>
#include <cstdint>
#include <optional>
#include <vector>

#include "dartplan/ground/ground_task.hpp"
#include "dartplan/solve/timed_plan.hpp"
#include "goal_groups.hpp"

namespace dartplan::solve::search {

struct InterleaveLimits {
  double seconds = 10;
  std::size_t max_expansions_per_group = 20'000;
  const std::atomic<bool>* interrupted = nullptr;
};

// The groups planned in this order; nullopt if one of them finds no plan within the limits
// (even after everything planned before it).
std::optional<TimedPlan> interleaved_plan(const ground::GroundTask& task, const std::vector<ObjectGroup>& groups,
                                          std::int64_t epsilon_units, const InterleaveLimits& limits);

}  // namespace dartplan::solve::search
