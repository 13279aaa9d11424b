#include <algorithm>
#include <array>

#include "dartplan/core/time_units.hpp"
#include "dartplan/ground/fluent_values.hpp"
#include "dartplan/ground/interference.hpp"
#include "dartplan/ground/unit_durations.hpp"
#include "dartplan/solve/sequential_search.hpp"

namespace dartplan::solve {

void SequentialPlan::append(const SequentialPlan& other) {
  if (!inside_previous.empty() || !other.inside_previous.empty()) {
    inside_previous.resize(actions.size(), false);
    inside_previous.insert(inside_previous.end(), other.inside_previous.begin(), other.inside_previous.end());
    inside_previous.resize(actions.size() + other.actions.size(), false);
  }
  actions.insert(actions.end(), other.actions.begin(), other.actions.end());
}

TimedPlan earliest_schedule(const ground::GroundTask& task, const SequentialPlan& plan, std::int64_t epsilon_units) {
  return EarliestScheduler(task, epsilon_units).schedule(plan);
}

EarliestScheduler::EarliestScheduler(const ground::GroundTask& task, std::int64_t epsilon_units)
    : task_(task), epsilon_units_(epsilon_units), durations_(ground::unit_durations(task)),
      touches_(ground::atom_touches(task)), fluent_touches_(ground::fluent_touches(task)),
      state_durations_(std::any_of(task.actions.begin(), task.actions.end(),
                                   [](const ground::GroundAction& a) { return a.duration.depends_on_state(); })) {}

std::vector<std::int64_t> EarliestScheduler::durations_of(const std::vector<ground::ActionId>& actions) const {
  std::vector<std::int64_t> out;
  out.reserve(actions.size());
  // Read from the fluents as the order leaves them where each starts (the schedule keeps every
  // read of a fluent after the same writes). An order the fluents do not allow gets the shortest
  // static duration; its plan fails validation, as it should.
  ground::FluentValues values = ground::initial_fluent_values(task_);
  for (const ground::ActionId a : actions) {
    const ground::GroundAction& action = task_.action(a);
    const ground::UnitDuration& unit = durations_[a];
    std::int64_t d = action.durative ? unit.lower : 0;
    if (state_durations_ && action.durative && action.duration.depends_on_state()) {
      d = ground::duration_in_state(action.duration, unit.lower, unit.upper, values).value_or(unit.lower);
    }
    if (state_durations_) {
      const std::optional<Rational> printed = action.durative ? std::optional(Rational(d, kUnitsPerSecond)) : std::nullopt;
      (void)ground::apply(task_.happening(action.start).effects.numeric, values, printed);
      if (action.durative) (void)ground::apply(task_.happening(action.end).effects.numeric, values, printed);
    }
    out.push_back(d);
  }
  return out;
}

TimedPlan EarliestScheduler::schedule(const SequentialPlan& sequence) const {
  const std::vector<ground::ActionId>& actions = sequence.actions;
  const ground::GroundTask& task = task_;
  const std::int64_t epsilon_units = epsilon_units_;
  const IdVector<ground::HappeningId, std::vector<ground::AtomTouch>>& touches = touches_;
  constexpr std::int64_t kNone = INT64_MIN;
  // By atom and role (read, add, delete): the latest time an event so placed touched it so.
  IdVector<ground::AtomId, std::array<std::int64_t, 3>> latest(task.atoms.size(), {kNone, kNone, kNone});
  const std::array<std::uint8_t, 3> roles{ground::kRead, ground::kAdd, ground::kDelete};
  IdVector<ground::ActionId, std::int64_t> last_end(task.actions.size(), kNone);
  // By fluent and role (read, additive update, assignment), likewise.
  const std::array<std::uint8_t, 3> fluent_roles{ground::kFluentRead, ground::kFluentAdditive, ground::kFluentAssign};
  IdVector<ground::FluentId, std::array<std::int64_t, 3>> latest_fluent(task.fluents.size(), {kNone, kNone, kNone});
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
  auto after_fluents = [&](ground::HappeningId h) {
    std::int64_t t = 0;
    for (const ground::FluentTouch& touch : fluent_touches_[h]) {
      for (std::size_t r = 0; r < 3; ++r) {
        const std::int64_t last = latest_fluent[touch.fluent][r];
        if (last != kNone && ground::fluent_touches_interfere(touch.roles, fluent_roles[r])) t = std::max(t, last + epsilon_units);
      }
    }
    return t;
  };
  auto place_fluents = [&](ground::HappeningId h, std::int64_t at) {
    for (const ground::FluentTouch& touch : fluent_touches_[h]) {
      for (std::size_t r = 0; r < 3; ++r) {
        if ((touch.roles & fluent_roles[r]) != 0) latest_fluent[touch.fluent][r] = std::max(latest_fluent[touch.fluent][r], at);
      }
    }
  };
  const std::vector<std::int64_t> lengths = durations_of(actions);
  // The earliest start of action i as every happening placed so far allows, each of its own
  // happenings `offset` after the start.
  auto earliest = [&](std::size_t i, std::int64_t offset) {
    const ground::GroundAction& action = task.action(actions[i]);
    const std::int64_t d = lengths[i];
    std::int64_t start = std::max(after_interfering(touches[action.start]), after_fluents(action.start)) - offset;
    if (last_end[actions[i]] != kNone) start = std::max(start, last_end[actions[i]] + epsilon_units - offset);
    if (action.durative) {
      start = std::max(start, std::max(after_interfering(touches[action.end]), after_fluents(action.end)) - d - offset);
    }
    return start;
  };
  TimedPlan plan;
  auto put = [&](std::size_t i, std::int64_t start) {
    const ground::ActionId a = actions[i];
    const ground::GroundAction& action = task.action(a);
    const std::int64_t d = lengths[i];
    place(touches[action.start], start);
    place_fluents(action.start, start);
    if (action.durative) {
      place(touches[action.end], start + d);
      place_fluents(action.end, start + d);
    }
    last_end[a] = start + d;
    plan.steps.push_back({a, start, d});
    plan.makespan = std::max(plan.makespan, start + d);
  };
  for (std::size_t i = 0; i < actions.size(); ++i) {
    // An envelope is placed as a pair: the inner action an ε after the outer's start. Its
    // happenings come between the outer's (the search checked the durations let them).
    if (sequence.inside(i + 1) && lengths[i + 1] + 2 * epsilon_units <= lengths[i]) {
      const std::int64_t start = std::max({earliest(i, 0), earliest(i + 1, epsilon_units), std::int64_t{0}});
      put(i, start);
      put(i + 1, start + epsilon_units);
      ++i;
      continue;
    }
    put(i, std::max<std::int64_t>(0, earliest(i, 0)));
  }
  std::stable_sort(plan.steps.begin(), plan.steps.end(),
                   [](const TimedStep& x, const TimedStep& y) { return x.start < y.start; });
  return plan;
}

}  // namespace dartplan::solve
