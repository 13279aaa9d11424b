#pragma once

// How each happening touches each atom (reads, adds, deletes it), counted as the validator counts
// interference: two happenings interfere when they touch one atom in different ways, and then
// they must be at least ε apart. Every encoding, the search's scheduler and the bounds read it.

#include <cstdint>
#include <vector>

#include "dartplan/core/strong_id.hpp"
#include "dartplan/ground/ground_task.hpp"

namespace dartplan::ground {

enum Role : std::uint8_t { kRead = 1, kAdd = 2, kDelete = 4 };

struct AtomTouch {
  AtomId atom;
  std::uint8_t roles = 0;  // a union of Role bits
};

// Two touches of one atom interfere unless both only read it, both only add it or both only
// delete it.
constexpr bool touches_interfere(std::uint8_t roles, std::uint8_t other_roles) {
  const bool single = roles == kRead || roles == kAdd || roles == kDelete;
  return !(roles == other_roles && single);
}

// By happening, sorted by atom, one entry per atom. Reads include an action's invariant at both
// its start and its end and the conditions of conditional effects (an end's at-start conditions
// are read by the start too).
IdVector<HappeningId, std::vector<AtomTouch>> atom_touches(const GroundTask& task);

}  // namespace dartplan::ground
