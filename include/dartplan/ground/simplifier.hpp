#pragma once

#include <cstddef>
#include <cstdint>

#include "dartplan/ground/ground_task.hpp"

namespace dartplan::ground {

struct SimplifyStats {
  std::size_t atoms_folded = 0;        // atoms no remaining happening changes: they keep their initial value
  std::size_t actions_impossible = 0;  // a condition on such an atom is false for ever
  std::size_t actions_irrelevant = 0;  // nothing they do can matter to the goal
  std::size_t actions_too_short = 0;   // start and end interfere, but it cannot last ε
};

// Simplifies a ground task for the encoder, keeping exactly its plans (up to leaving out
// actions no plan needs): atoms that no happening adds or deletes are folded into the
// conditions that read them (so they need no state and no ε-separation), actions whose
// conditions thereby become false are removed, and so are actions that are not relevant:
// relevance runs backwards from the goal (an action is relevant if it adds an atom a relevant
// condition needs true, or deletes one it needs false; its conditions are then relevant too).
// Repeats until nothing changes; renumbers atoms and happenings and rebuilds the indexes.
// With the plan's ε (in time units; 0: not known), a durative action whose start and end
// interfere (so must be ε apart) but whose longest duration is shorter than ε is removed too.
// Takes the task by value: a caller done with the grounder's task moves it in, saving a copy.
GroundTask simplify(GroundTask task, SimplifyStats* stats = nullptr, std::int64_t epsilon_units = 0);

}  // namespace dartplan::ground
