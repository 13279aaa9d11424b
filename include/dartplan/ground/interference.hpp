#pragma once

// How each happening touches each atom (reads, adds, deletes it) and each fluent, counted as the
// validator counts interference: two happenings interfere when they touch one atom in different ways, and then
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
// The same for one action's start and end (an instantaneous action's all at its start), where
// only a few actions are looked at (a plan's steps) and the whole table would be large.
struct ActionTouches {
  std::vector<AtomTouch> start;
  std::vector<AtomTouch> end;
};
ActionTouches atom_touches_of(const GroundTask& task, ActionId action);

// The fluents touched by each happening, read where atom_touches reads atoms (and the amounts of
// updates, and a duration read from the state at the start), updated additively (increase,
// decrease) or assigned; sorted by fluent, one entry per fluent.
enum FluentRole : std::uint8_t { kFluentRead = 1, kFluentAdditive = 2, kFluentAssign = 4 };
struct FluentTouch {
  FluentId fluent;
  std::uint8_t roles = 0;
};
IdVector<HappeningId, std::vector<FluentTouch>> fluent_touches(const GroundTask& task);
// As the validator counts them: a read and a write, or two writes not both additive, interfere.
constexpr bool fluent_touches_interfere(std::uint8_t roles, std::uint8_t other) {
  const bool writes = (roles & (kFluentAdditive | kFluentAssign)) != 0;
  const bool other_writes = (other & (kFluentAdditive | kFluentAssign)) != 0;
  if (((roles & kFluentRead) != 0 && other_writes) || ((other & kFluentRead) != 0 && writes)) return true;
  return writes && other_writes && ((roles | other) & kFluentAssign) != 0;
}


}  // namespace dartplan::ground
