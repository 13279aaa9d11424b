#pragma once

// What every encoding needs to know about a ground task before it encodes anything: which
// constructs it cannot express, and how each happening touches each atom (read, add, delete),
// counted as the validator counts interference.

#include <cstdint>
#include <vector>

#include "dartplan/ground/ground_task.hpp"

namespace dartplan::encodings {

enum Role : std::uint8_t { kRead = 1, kAdd = 2, kDelete = 4 };

struct AtomTouch {
  std::uint32_t atom;
  std::uint8_t roles;  // a union of Role bits
};

// By happening, sorted by atom, one entry per atom. Reads include an action's invariant at both
// its start and its end and the conditions of conditional effects.
std::vector<std::vector<AtomTouch>> atom_touches(const ground::GroundTask& task);

// Throws UnsupportedTask naming the first construct no encoding handles yet: timed initial
// literals, numeric conditions or effects, `over all` conditions of conditional effects; and,
// unless `conditional_effects_ok`, conditional effects at all. `encodings` names who refuses.
void require_expressible(const ground::GroundTask& task, bool conditional_effects_ok, const char* encodings);

}  // namespace dartplan::encodings
