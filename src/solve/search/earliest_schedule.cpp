#include <algorithm>
#include <array>

#include "dartplan/ground/interference.hpp"
#include "dartplan/ground/unit_durations.hpp"
#include "dartplan/solve/sequential_search.hpp"

namespace dartplan::solve {

TimedPlan earliest_schedule(const ground::GroundTask& task, const std::vector<ground::ActionId>& actions,
                            std::int64_t epsilon_units) {
  return EarliestScheduler(task, epsilon_units).schedule(actions);
}

EarliestScheduler::EarliestScheduler(const ground::GroundTask& task, std::int64_t epsilon_units)
    : task_(task), epsilon_units_(epsilon_units), durations_(ground::unit_durations(task)),
      touches_(ground::atom_touches(task)) {}

TimedPlan EarliestScheduler::schedule(const std::vector<ground::ActionId>& actions) const {
  const ground::GroundTask& task = task_;
  const std::int64_t epsilon_units = epsilon_units_;
  const IdVector<ground::ActionId, ground::UnitDuration>& durations = durations_;
  const IdVector<ground::HappeningId, std::vector<ground::AtomTouch>>& touches = touches_;
  constexpr std::int64_t kNone = INT64_MIN;
  // By atom and role (read, add, delete): the latest time an event so placed touched it so.
  IdVector<ground::AtomId, std::array<std::int64_t, 3>> latest(task.atoms.size(), {kNone, kNone, kNone});
  const std::array<std::uint8_t, 3> roles{ground::kRead, ground::kAdd, ground::kDelete};
  IdVector<ground::ActionId, std::int64_t> last_end(task.actions.size(), kNone);
  // The earliest time an event touching like `list` may happen: an ε after every earlier touch
  // it interferes with (two touches interfere unless both only read, only add or only delete).
  auto after_interfering = [&](const std::vector<ground::AtomTouch>& list) {
    std::int64_t t = 0;
    for (const ground::AtomTouch& touch : list) {
      for (std::size_t r = 0; r < 3; ++r) {
        if (touch.roles == roles[r] || latest[touch.atom][r] == kNone) continue;
        t = std::max(t, latest[touch.atom][r] + epsilon_units);
      }
    }
    return t;
  };
  auto place = [&](const std::vector<ground::AtomTouch>& list, std::int64_t at) {
    for (const ground::AtomTouch& touch : list) {
      for (std::size_t r = 0; r < 3; ++r) {
        if ((touch.roles & roles[r]) != 0) latest[touch.atom][r] = std::max(latest[touch.atom][r], at);
      }
    }
  };
  TimedPlan plan;
  for (const ground::ActionId a : actions) {
    const ground::GroundAction& action = task.action(a);
    const std::int64_t d = action.durative ? durations[a].lower : 0;
    const std::vector<ground::AtomTouch>& at_start = touches[action.start];
    std::int64_t start = after_interfering(at_start);
    if (last_end[a] != kNone) start = std::max(start, last_end[a] + epsilon_units);
    if (action.durative) start = std::max(start, after_interfering(touches[action.end]) - d);
    place(at_start, start);
    if (action.durative) place(touches[action.end], start + d);
    last_end[a] = start + d;
    plan.steps.push_back({a, start, d});
    plan.makespan = std::max(plan.makespan, start + d);
  }
  std::stable_sort(plan.steps.begin(), plan.steps.end(),
                   [](const TimedStep& x, const TimedStep& y) { return x.start < y.start; });
  return plan;
}

}  // namespace dartplan::solve
