#pragma once

#include <vector>

#include "dartplan/ground/grounder.hpp"
#include "dartplan/ground/ground_task.hpp"
#include "dartplan/ground/normal_action.hpp"
#include "reachability.hpp"

namespace dartplan::ground {

// Turns what the fixpoint made into the GroundTask: keeps the actions that can finish and that
// change something, grounds the goal and the metric, numbers the atoms and fluents that remain
// densely, splits actions into happenings and indexes who reads, adds, deletes and writes what.
class TaskBuilder {
 public:
  TaskBuilder(const pddl::Domain& domain, const pddl::Problem& problem, ReachabilityGrounder& fixpoint)
      : domain_(domain), problem_(problem), fixpoint_(fixpoint) {}

  GroundTask build(const std::vector<NormalConjunction>& goal, GroundingStats& stats);

 private:
  void ground_goal(const std::vector<NormalConjunction>& goal, GroundTask& task);
  void renumber(GroundTask& task);

  const pddl::Domain& domain_;
  const pddl::Problem& problem_;
  ReachabilityGrounder& fixpoint_;
};

}  // namespace dartplan::ground
