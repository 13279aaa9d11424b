#pragma once

// How many of each macro's relaxed needs a state lacks: where the relaxed heuristics start.
// Counting them from the state's atoms costs a walk over every true atom of the task (most
// atoms of a large task are true in every state: free points, connections); the states one
// search evaluates differ from each other in a few atoms, so the counts are kept for a
// reference state and moved along the atoms that differ from it.

#include <algorithm>
#include <cstdint>
#include <vector>

#include "macro_task.hpp"

namespace dartplan::solve::search {

class NeedCounts {
 public:
  explicit NeedCounts(const MacroTask& task) : task_(task) {}

  // `out[m]`: how many of macro m's relaxed needs (numeric facts included) do not hold in `s`.
  void lacking(const State& s, IdVector<MacroId, std::uint32_t>& out);

 private:
  void rebase(const State& s);

  // More atoms than this apart, counting from the state itself is as cheap: it becomes the
  // reference.
  static constexpr std::size_t kRebaseAfter = 256;

  const MacroTask& task_;
  State reference_;  // empty until the first state
  IdVector<MacroId, std::uint32_t> reference_counts_;  // over the atoms only, not numeric facts
  std::vector<ground::AtomId> differing_;
};

// The goal disjuncts' positive atoms that do not hold, sorted and each once: those whose final
// estimates a relaxed search waits for before it may stop.
template <class Holds>
std::vector<ground::AtomId> goal_atoms_lacking(const std::vector<ground::Conjunction>& goals, Holds holds) {
  std::vector<ground::AtomId> out;
  for (const ground::Conjunction& g : goals) {
    for (const ground::Literal& l : g.literals) {
      if (l.positive && !holds(l.atom)) out.push_back(l.atom);
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace dartplan::solve::search
