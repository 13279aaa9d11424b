#pragma once

#include <vector>

#include "dartplan/ground/ground_task.hpp"

namespace dartplan::ground {

// Splits a task into independent parts: groups of actions that share no atom, each with the
// goal literals on its atoms. Plans of the parts, put together, are plans of the whole, with no
// interference between parts; the whole's makespan is the largest part's. Returns no parts
// when the task does not split (one group, a disjunctive goal, timed literals, numeric
// fluents): a copy of the whole would cost as much as grounding it on large tasks.
struct TaskPart {
  GroundTask task;
  IdVector<ActionId, ActionId> actions;  // by the part's ActionId: the whole task's
};
std::vector<TaskPart> split_independent(const GroundTask& task);

}  // namespace dartplan::ground
