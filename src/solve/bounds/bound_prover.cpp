#include "dartplan/solve/bound_prover.hpp"

#include <algorithm>

#include "dartplan/solve/lower_bound.hpp"

namespace dartplan::solve {

const char* to_string(UnsolvableBy by) {
  switch (by) {
    case UnsolvableBy::kRelaxedReachability: return "relaxed reachability";
    case UnsolvableBy::kTemporalRelaxation: return "temporal relaxation";
    case UnsolvableBy::kPairs: return "h2";
  }
  return "?";
}


// Trains that must all cross one single-track segment wait for each other: the one-machine
// bound sees what no relaxation of atoms does.
void BoundProver::add_resource_bound(const ground::GroundTask& relaxed, BoundVerdict& verdict) const {
  const std::optional<ResourceBound> resource = resource_lower_bound(relaxed, verdict.earliest, epsilon_units_);
  if (!resource || resource->makespan <= verdict.makespan) return;
  verdict.makespan = resource->makespan;
  std::string atoms;
  for (const ground::AtomId a : resource->resource) atoms += (atoms.empty() ? "" : " ") + ground::atom_name(relaxed, relaxed.atom(a));
  verdict.source = "one-machine bound: " + std::to_string(resource->jobs) + " jobs on " + atoms;
}

BoundVerdict BoundProver::prove() const {
  BoundVerdict verdict;
  if (!task_.solvable_in_relaxation()) {
    std::string atoms;
    for (const ground::GroundAtom& atom : task_.unreachable_goal_atoms) atoms += " " + ground::atom_name(task_, atom);
    verdict.unsolvable = {UnsolvableBy::kRelaxedReachability,
                          "the goal is unreachable even ignoring delete effects; unreachable goal atoms:" + atoms};
    return verdict;
  }
  // The bounds read negative conditions through complement atoms.
  const std::optional<ground::GroundTask> complemented = complement_negations(task_);
  const ground::GroundTask& relaxed = complemented ? *complemented : task_;
  EarliestTimes earliest = earliest_times(relaxed, epsilon_units_);
  const std::optional<std::int64_t> hmax = makespan_lower_bound(relaxed, earliest);
  if (!hmax) {
    verdict.unsolvable = {UnsolvableBy::kTemporalRelaxation, "the goal is unreachable once durations are taken into account"};
    return verdict;
  }
  verdict.makespan = *hmax;
  verdict.source = "temporal h-max";
  verdict.earliest = std::move(earliest.happenings);
  // Pairs see what single atoms miss (a train rescued by an engine cannot also drive itself).
  const std::optional<PairBound> pairs = pair_lower_bound(relaxed, epsilon_units_);
  if (!pairs) {
    add_resource_bound(relaxed, verdict);
    return verdict;
  }
  if (!pairs->makespan) {
    std::string why = "no state can hold all of the goal";
    if (pairs->never_together) {
      // A complement atom (past the task's own) stands for the atom's absence.
      auto name = [&](ground::AtomId a) {
        const std::string atom = ground::atom_name(relaxed, relaxed.atom(a));
        return a.index() < task_.atoms.size() ? atom : "(not " + atom + ")";
      };
      why = "the goal atoms " + name(pairs->never_together->first) + " and " + name(pairs->never_together->second) +
            " can never hold together";
    }
    verdict.unsolvable = {UnsolvableBy::kPairs, why + " (temporal h2, deletes counted)"};
    return verdict;
  }
  if (*pairs->makespan > verdict.makespan) verdict.source = "temporal h2";
  verdict.makespan = std::max(verdict.makespan, *pairs->makespan);
  for (const ground::HappeningId h : verdict.earliest.ids()) {
    verdict.earliest[h] = std::max(verdict.earliest[h], pairs->happenings[h]);
  }
  add_resource_bound(relaxed, verdict);
  return verdict;
}

std::optional<JobShopBound> BoundProver::job_shop(const BoundVerdict& verdict, std::int64_t plan_makespan, double seconds) const {
  if (verdict.unsolvable || plan_makespan <= verdict.makespan) return std::nullopt;
  const std::optional<ground::GroundTask> complemented = complement_negations(task_);
  const ground::GroundTask& relaxed = complemented ? *complemented : task_;
  return job_shop_lower_bound(relaxed, verdict.earliest, epsilon_units_, verdict.makespan, plan_makespan, seconds);
}

IdVector<ground::HappeningId, std::int64_t> BoundProver::times_to_end() const {
  const std::optional<ground::GroundTask> complemented = complement_negations(task_);
  return solve::times_to_end(complemented ? *complemented : task_, epsilon_units_);
}

}  // namespace dartplan::solve
