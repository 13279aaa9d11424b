#pragma once

// Happenings placed at fixed times, as the interleaving search sees them: for every atom, when it
// is written and to what, what the placed happenings need of it and when, and when it is
// touched (for ε-separation). Time x stands for the state after every write at a time ≤ x, so a
// condition read at a happening at τ needs the state at τ − 1 (a write at τ itself would be
// interfering, hence ε away), an invariant of an execution [s, e] the states s .. e − 1, and a
// goal reached for good the state at kForever.

#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "dartplan/core/strong_id.hpp"
#include "dartplan/ground/ground_task.hpp"
#include "dartplan/ground/interference.hpp"
#include "dartplan/ground/unit_durations.hpp"
#include "dartplan/solve/timed_plan.hpp"

namespace dartplan::solve::search {

inline constexpr std::int64_t kForever = INT64_MAX / 4;

struct AtomWrite {
  std::int64_t time;
  bool value;
};
// The atom has `value` in every state from..to (inclusive).
struct AtomNeed {
  std::int64_t from;
  std::int64_t to;
  bool value;
};
struct AtomTouchAt {
  std::int64_t time;
  std::uint8_t roles;
};

// What one ground action does to atoms, per happening, precomputed: its writes (an atom a
// happening adds and deletes is added, as PDDL 2.1 applies deletes first), its conditions.
struct ActionShape {
  bool durative = false;
  std::int64_t duration = 0;  // units (the lower bound of a flexible duration)
  std::vector<std::pair<ground::AtomId, bool>> start_writes, end_writes;
  std::vector<ground::Literal> start_needs, invariant, end_needs;
};

// Receives what placing an execution adds: the shape of `emit_execution` below.
template <class Sink>
void emit_execution(const ground::GroundTask& task, const ActionShape& shape,
                    const IdVector<ground::HappeningId, std::vector<ground::AtomTouch>>& touches, ground::ActionId id,
                    std::int64_t start, Sink& sink) {
  const ground::GroundAction& action = task.action(id);
  const std::int64_t end = start + shape.duration;
  sink.add_execution(id, start, end);
  auto happening = [&](ground::HappeningId h, std::int64_t at, const std::vector<std::pair<ground::AtomId, bool>>& writes,
                       const std::vector<ground::Literal>& needs) {
    for (const ground::Literal& l : needs) sink.add_need(l.atom, AtomNeed{at - 1, at - 1, l.positive});
    for (const auto& [atom, value] : writes) sink.add_write(atom, AtomWrite{at, value});
    for (const ground::AtomTouch& t : touches[h]) sink.add_touch(t.atom, AtomTouchAt{at, t.roles});
  };
  happening(action.start, start, shape.start_writes, shape.start_needs);
  if (!shape.durative) return;
  happening(action.end, end, shape.end_writes, shape.end_needs);
  for (const ground::Literal& l : shape.invariant) sink.add_need(l.atom, AtomNeed{start, end - 1, l.positive});
}

// What the placed happenings need and do not have: the atom must be written to `value` at a
// time ≤ `deadline` (an execution that was removed, a train that left a point, is to be
// replaced by one that does the same in time).
struct Debt {
  ground::AtomId atom;
  bool value;
  std::int64_t deadline;
  auto operator<=>(const Debt&) const = default;
};

// What a timeline knows of the task before anything is placed: every action's shape, whether
// its duration is usable, every happening's atom touches. Computed once for the timelines of one
// task (a weave's orders and solo plans, large-neighbourhood search's repairs): it is a pass over
// every action with its durations in exact arithmetic.
struct ActionShapes {
  explicit ActionShapes(const ground::GroundTask& task);
  IdVector<ground::ActionId, ActionShape> shapes;
  IdVector<ground::ActionId, bool> usable;
  IdVector<ground::HappeningId, std::vector<ground::AtomTouch>> touches_by_happening;
};

class Timeline {
 public:
  Timeline(const ground::GroundTask& task, std::int64_t epsilon_units);
  // With the task's shapes computed before (of this task).
  Timeline(const ground::GroundTask& task, std::shared_ptr<const ActionShapes> shapes, std::int64_t epsilon_units);

  const ground::GroundTask& task() const { return task_; }
  std::int64_t epsilon() const { return epsilon_; }
  const ActionShape& shape(ground::ActionId a) const { return shapes_->shapes[a]; }
  const std::vector<ground::AtomTouch>& touches_of(ground::HappeningId h) const { return shapes_->touches_by_happening[h]; }
  bool usable(ground::ActionId a) const { return shapes_->usable[a]; }

  // Places an execution of `action` from `start` (its end a duration later).
  void place(ground::ActionId action, std::int64_t start);
  // The atom must keep this value for good (a goal reached by a group planned earlier).
  void require_forever(const ground::Literal& literal);

  bool initially(ground::AtomId atom) const { return initial_[atom]; }
  const std::vector<AtomWrite>& writes(ground::AtomId atom) const { return writes_[atom]; }
  const std::vector<AtomNeed>& needs(ground::AtomId atom) const { return needs_[atom]; }
  const std::vector<AtomTouchAt>& touches(ground::AtomId atom) const { return touched_[atom]; }
  // The times at which whether a happening fits may change on the atom, sorted: its writes,
  // its touches and the last states its needs cover (before kForever).
  const std::vector<std::int64_t>& event_times(ground::AtomId atom) const { return event_times_[atom]; }
  const std::vector<std::pair<std::int64_t, std::int64_t>>& executions(ground::ActionId a) const { return executions_[a]; }
  // The value in the state at time x (after every placed write at a time ≤ x).
  bool value(ground::AtomId atom, std::int64_t x) const;
  // The latest time at which the atom is true in the state (kForever: true for good; -1: never).
  std::int64_t last_true(ground::AtomId atom) const { return last_true_[atom]; }
  // Whether a timed literal sets the atom other than `value` after time x: a write at x does
  // not last (nothing else in the timeline overrides a write without a need saying so).
  bool undone_by_timed_literal(ground::AtomId atom, std::int64_t x, bool value) const;
  // The needs the placed writes do not meet (the first of each atom and value).
  std::vector<Debt> debts() const;
  // The latest time of a placed happening (0 if none).
  std::int64_t end() const { return end_; }

  // The placed executions as a plan, sorted by start time.
  TimedPlan plan() const;
  const IdVector<ground::HappeningId, std::vector<ground::AtomTouch>>& all_touches() const {
    return shapes_->touches_by_happening;
  }

  // The sink interface of emit_execution.
  void add_execution(ground::ActionId id, std::int64_t start, std::int64_t end);
  void add_need(ground::AtomId atom, AtomNeed need);
  void add_write(ground::AtomId atom, AtomWrite write);
  void add_touch(ground::AtomId atom, AtomTouchAt touch);

 private:
  const ground::GroundTask& task_;
  std::int64_t epsilon_;
  std::shared_ptr<const ActionShapes> shapes_;
  IdVector<ground::AtomId, bool> initial_;
  IdVector<ground::AtomId, std::vector<AtomWrite>> writes_;
  IdVector<ground::AtomId, std::vector<AtomNeed>> needs_;
  IdVector<ground::AtomId, std::vector<AtomTouchAt>> touched_;
  IdVector<ground::AtomId, std::vector<std::int64_t>> event_times_;
  IdVector<ground::AtomId, std::vector<AtomWrite>> timed_writes_;  // the timed literals' writes, by time
  IdVector<ground::AtomId, std::int64_t> last_true_;  // the latest state in which it is true; -1: none
  IdVector<ground::ActionId, std::vector<std::pair<std::int64_t, std::int64_t>>> executions_;
  std::vector<TimedStep> steps_;
  std::int64_t end_ = 0;
};

}  // namespace dartplan::solve::search
