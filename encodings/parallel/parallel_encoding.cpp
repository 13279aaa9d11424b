#include "parallel_encoding.hpp"

namespace dartplan::encodings {

z3::expr ParallelEncoding::occurrence_time(std::size_t /*k*/, const std::string& name) { return new_int(name); }

// For each atom: any number of occurrences that only read it may share a step, or any number
// that only add it, or only delete it; one that touches it in two ways excludes all others.
// So at most one "group" per atom is active: the pure readers, the pure adders, the pure
// deleters, or one mixed occurrence (a pseudo-Boolean at-most-one, linear in the touches).
void ParallelEncoding::exclude_within_step(std::size_t k, const std::vector<Occurrence>& occurrences,
                                           const StepTouches& touches) {
  for (const ground::AtomId atom : touches.touched) {
    const std::vector<Touch>& list = touches.by_atom[atom];
    if (list.size() < 2) continue;
    z3::expr_vector groups(context_);
    for (const std::uint8_t role : {ground::kRead, ground::kAdd, ground::kDelete}) {
      std::vector<const Touch*> pure;
      for (const Touch& t : list) {
        if (t.roles == role) pure.push_back(&t);
      }
      if (pure.size() == 1) {
        groups.push_back(occurrences[pure.front()->occurrence].x);
      } else if (pure.size() > 1) {
        const z3::expr group =
            new_bool("g" + std::to_string(role) + "_" + std::to_string(atom.index()) + "_" + std::to_string(k));
        for (const Touch* t : pure) add(z3::implies(occurrences[t->occurrence].x, group));
        groups.push_back(group);
      }
    }
    for (const Touch& t : list) {
      if (t.roles != ground::kRead && t.roles != ground::kAdd && t.roles != ground::kDelete) {
        groups.push_back(occurrences[t.occurrence].x);
      }
    }
    if (groups.size() > 1) add(z3::atmost(groups, 1));
  }
}

}  // namespace dartplan::encodings
