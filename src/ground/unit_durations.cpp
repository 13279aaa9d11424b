#include "dartplan/ground/unit_durations.hpp"

#include <algorithm>

#include "dartplan/core/time_units.hpp"

namespace dartplan::ground {

IdVector<ActionId, UnitDuration> unit_durations(const GroundTask& task) {
  IdVector<ActionId, UnitDuration> out(task.actions.size());
  for (const ActionId a : task.actions.ids()) {
    const GroundAction& action = task.action(a);
    if (!action.durative) continue;
    const DurationBounds& d = action.duration;
    UnitDuration& u = out[a];
    if (d.fixed()) {
      u.lower = u.upper = std::max<std::int64_t>(1, to_units(*d.lower, Rounding::kNearest).value_or(0));
      continue;
    }
    u.lower = d.lower ? std::max<std::int64_t>(1, to_units(*d.lower, Rounding::kUp).value_or(kUnboundedUnits)) : 1;
    u.upper = d.upper ? to_units(*d.upper, Rounding::kDown).value_or(0) : kUnboundedUnits;
    u.usable = u.lower <= u.upper;
  }
  return out;
}

}  // namespace dartplan::ground
