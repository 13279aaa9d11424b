#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "dartplan/ground/ground_task.hpp"

namespace dartplan::solve {

inline constexpr std::int64_t kNever = INT64_MAX;

// The earliest time (units) each atom can be added and each happening can happen, by the
// relaxation below; kNever if not at all.
struct EarliestTimes {
  std::vector<std::int64_t> atoms;
  std::vector<std::int64_t> happenings;
};
EarliestTimes earliest_times(const ground::GroundTask& task, std::int64_t epsilon_units);

// An admissible lower bound on the makespan, in units: the earliest time each atom can be added
// when deletes and resource conflicts are ignored (temporal h-max). A happening reads an atom an
// ε after the happening that added it; an end comes its minimal duration after its start;
// conditional effects count as unconditional; a timed literal's atom is there from its time. The
// goal's bound is the latest of its atoms (the
// best disjunct). nullopt if the goal is unreachable.
std::optional<std::int64_t> makespan_lower_bound(const ground::GroundTask& task, std::int64_t epsilon_units);
std::optional<std::int64_t> makespan_lower_bound(const ground::GroundTask& task, const EarliestTimes& times);

}  // namespace dartplan::solve
