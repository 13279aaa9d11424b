#pragma once

// Goals reached group after group: the goal's literals grouped by the first argument of their
// atoms (a train's, a package's goals), each group's search starting where the last ended with
// the earlier groups still required. Routes need this: with every train's goals at once the
// search runs trains head-on into each other and wanders; one train after another always gets
// through a network where each has its own depot.

#include <optional>
#include <vector>

#include "dartplan/pddl/ids.hpp"
#include "greedy_search.hpp"
#include "macro_task.hpp"
#include "relaxed_heuristic.hpp"

namespace dartplan::solve::search {

// Goal literals about one object (the first argument of their atoms; none for atoms without).
struct ObjectGroup {
  std::optional<pddl::ObjectId> object;
  std::vector<ground::Literal> goals;
};

// The goal's literals by the first argument of their atom, in order of first appearance.
std::vector<ObjectGroup> goal_groups(const ground::GroundTask& task, const ground::Conjunction& goal);

// Each group's plan on its own from `initial`, if every one moves only its own object: nullopt
// as soon as one has an action about (first argument) another group's object, or is not found
// by helpful actions alone (kHelpfulActionsOnly) within the limits.
std::optional<std::vector<std::vector<MacroId>>> separable_solo_plans(const MacroTask& task, RelaxedHeuristic& heuristic,
                                                                       const std::vector<ObjectGroup>& groups,
                                                                       const State& initial, const GreedyLimits& limits);

// Starting with the first group, next the one whose solo plan, scheduled after the last one's,
// lengthens the pair's makespan least.
std::vector<std::size_t> least_interfering_order(const ground::GroundTask& task, const std::vector<SequentialPlan>& solo);

// The groups' goals reached in order, each search from where the last ended with the earlier
// groups still required. A group whose search fails within its share of the work goes to the
// back of the queue: it may need a later group to move first (two trains meeting head-on where
// only one can step aside). nullopt once every waiting group has failed since the last success.
std::optional<std::vector<MacroId>> group_after_group(const MacroTask& task, RelaxedHeuristic& heuristic,
                                                      const std::vector<ObjectGroup>& groups, State at,
                                                      const GreedyLimits& limits);

}  // namespace dartplan::solve::search
