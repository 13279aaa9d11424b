#pragma once

// Objects whose goal is a position (a train's `train-at`): the graph of the object's positions
// and moves, and the least time from each position to the goal. The one-machine bound reads it
// for the jobs on a resource, and the times to the end for what each move leaves to do.

#include <cstdint>
#include <optional>
#include <vector>

#include "dartplan/ground/ground_task.hpp"
#include "dartplan/ground/unary_resources.hpp"
#include "dartplan/ground/unit_durations.hpp"

namespace dartplan::solve {

inline constexpr std::uint32_t kNoPosition = UINT32_MAX;

// An object's position: the atoms of one predicate with the object first, of which at most one
// holds at any time, because every happening that adds one belongs to an action whose start
// needs one and deletes it (a train's `train-at`). Moves are the edges between positions, which
// are numbered from 0 in `atoms`.
struct Move {
  ground::ActionId action;
  std::uint32_t from;
  std::uint32_t to;
  std::int64_t delay;  // from the action's start to the add of `to` (the least, if at the end)
  bool at_end;         // the action's end adds `to`
};

struct Positions {
  std::vector<ground::AtomId> atoms;
  std::vector<Move> moves;
  std::uint32_t initial = kNoPosition;
  // The moves (indices) leaving and entering each position: a scan of every move per position
  // visited was nine tenths of this bound on the paper suite's 74-train networks (5 s).
  std::vector<std::vector<std::uint32_t>> leaving, entering;
};

// A goal atom that is an object's position, with the object's positions and moves, and the
// least time from each position being reached to the goal being reached (kNever where it cannot
// lead there): each move starts an ε after its position was reached (it reads it) and reaches
// the next after its delay.
struct PositionTarget {
  Positions positions;
  std::uint32_t goal;
  ground::AtomId goal_atom;
  std::vector<std::int64_t> time_to_goal;
};

// The targets of the goal's positive atoms (one per object and predicate); none where the
// task's goal has more than one disjunct.
std::vector<PositionTarget> position_targets(const ground::GroundTask& task, const IdVector<ground::AtomId, ground::AtomWriters>& writers,
                                             const IdVector<ground::ActionId, ground::UnitDuration>& durations,
                                             std::int64_t epsilon_units);

// The least time from the start of one of the moves `from` (indices) to each position being
// reached (kNever where none leads there): the move reaches its `to` after its delay; each move
// after it starts an ε after its position was reached and reaches the next after its delay.
std::vector<std::int64_t> times_after(const Positions& p, const std::vector<std::uint32_t>& from, std::int64_t epsilon);

// A way of moves from the initial position to `goal` (the fewest), or nothing if there is none.
std::optional<std::vector<std::uint32_t>> some_way(const Positions& p, std::uint32_t goal);

// Whether `goal` can be reached from the initial position without the moves `banned` marks.
// `seen` is scratch of a size at least the positions'.
bool reachable_without(const Positions& p, std::uint32_t goal, const IdVector<ground::ActionId, bool>& banned,
                       std::vector<bool>& seen, std::vector<std::uint32_t>& stack);

}  // namespace dartplan::solve
