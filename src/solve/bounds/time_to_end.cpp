#include <algorithm>

#include "dartplan/ground/unary_resources.hpp"
#include "dartplan/ground/unit_durations.hpp"
#include "dartplan/solve/lower_bound.hpp"
#include "object_positions.hpp"

namespace dartplan::solve {

IdVector<ground::HappeningId, std::int64_t> times_to_end(const ground::GroundTask& task, std::int64_t epsilon_units) {
  IdVector<ground::HappeningId, std::int64_t> out(task.happenings.size(), 0);
  const IdVector<ground::AtomId, ground::AtomWriters> writers = ground::atom_writers(task);
  const IdVector<ground::ActionId, ground::UnitDuration> durations = ground::unit_durations(task);
  for (const PositionTarget& target : position_targets(task, writers, durations, epsilon_units)) {
    for (const Move& move : target.positions.moves) {
      const std::int64_t left = target.time_to_goal[move.to];
      if (left == kNever) continue;  // a move that cannot lead to the goal: no way to bound it
      const ground::GroundAction& action = task.action(move.action);
      // The position is reached at the start, or at the end, at least the least duration on.
      out[action.start] = std::max(out[action.start], move.delay + left);
      if (move.at_end) out[action.end] = std::max(out[action.end], left);
    }
  }
  return out;
}

}  // namespace dartplan::solve
