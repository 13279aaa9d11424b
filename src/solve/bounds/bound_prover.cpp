#include "dartplan/solve/bound_prover.hpp"

#include <algorithm>

#include "dartplan/solve/lower_bound.hpp"

namespace dartplan::solve {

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
  verdict.earliest = std::move(earliest.happenings);
  // Pairs see what single atoms miss (a train rescued by an engine cannot also drive itself).
  const std::optional<PairBound> pairs = pair_lower_bound(relaxed, epsilon_units_);
  if (!pairs) return verdict;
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
  verdict.makespan = std::max(verdict.makespan, *pairs->makespan);
  for (const ground::HappeningId h : verdict.earliest.ids()) {
    verdict.earliest[h] = std::max(verdict.earliest[h], pairs->happenings[h]);
  }
  return verdict;
}

}  // namespace dartplan::solve
