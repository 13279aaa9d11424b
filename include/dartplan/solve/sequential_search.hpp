#pragma once

// A quick way to some plan: greedy best-first search over the ground task with one action at a
// time, each running from start to end before the next starts (an ε apart), guided by the
// additive relaxed-plan heuristic. Such a plan is valid whenever it is found (tasks that need
// concurrency have none) and is usually far from the shortest makespan; the solve loop uses it
// as a first answer and as a warm start for encodings that can take one.

#include <atomic>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include "dartplan/ground/fluent_values.hpp"
#include "dartplan/ground/ground_task.hpp"
#include "dartplan/ground/interference.hpp"
#include "dartplan/ground/task_features.hpp"
#include "dartplan/ground/unit_durations.hpp"
#include "dartplan/solve/timed_plan.hpp"

namespace dartplan::solve {

// The searches spend a budget of work, not of time, so that the same task gets the same plan on
// any machine: a state the greedy search generates costs the task's size (atoms plus actions,
// what computing its estimate walks), and each phase gets a fixed part of `work`. The clock is
// only a cap: if `seconds` pass first, the search returns what it has and says so in
// `*cut_short` (where given), and only then may the answer depend on the machine.
struct SequentialSearchLimits {
  double seconds = 10;
  std::size_t max_states = 2'000'000;  // per search, whatever the work budget: a memory bound
  const std::atomic<bool>* interrupted = nullptr;
  std::uint64_t work = kDefaultSearchWork;
  bool* cut_short = nullptr;
  std::int64_t epsilon_units = 1;  // how far apart the scheduler puts interfering happenings
  // The interleaving search's first plan: how long past `seconds` the groups it places after
  // everything to finish in time may still take (the last few, where the pace misjudged).
  double grace_seconds = 0;

  // About 4 s of the greedy search on this project's reference machine (2 cores) when it was
  // calibrated: 8 loops x 8 trains, 2343 units a state, 17 k states a second (40 M units a
  // second). h_add has since become about 1.5 times faster; the budget, and so the plans, stay.
  static constexpr std::uint64_t kDefaultSearchWork = 160'000'000;
};

// Actions in execution order, each from start to end before the next, except where one runs
// inside the one before it (an envelope): it starts an ε after that one's start and ends an ε
// or more before its end, living on what the outer action's start gives and its end takes away
// (mending a fuse while a match burns).
struct SequentialPlan {
  std::vector<ground::ActionId> actions;
  std::vector<bool> inside_previous;  // by action; empty: none
  bool inside(std::size_t i) const { return i < inside_previous.size() && inside_previous[i]; }
  void append(const SequentialPlan& other);
};

// What the searches (this one and the interleaving search below) take, for the feature table
// (solve/feature_table.hpp).
std::vector<ground::FeatureSupport> search_features();

// A plan, or nullopt if none was found within the limits. Tasks with conditional effects or
// timed literals are not searched (nullopt). Numeric fluents are: each state holds their values,
// and a duration read from them is the one its start reads. Where an atom only ever holds while
// the action whose start gives it runs (a match's light, a turned doorknob), the actions needing
// it are searched inside those (envelopes).
std::optional<SequentialPlan> find_sequential_plan(const ground::GroundTask& task, const SequentialSearchLimits& limits);

// Where the goal falls into groups by object (goal_groups), the groups planned one after another
// into one timeline, each around the timed happenings of those before (interleaved_planner.hpp);
// nullopt if the task has fewer than two groups, cannot be searched, has numeric conditions,
// updates or durations, or a group finds no plan.
// Timed literals are fixed happenings of the timeline; with them, one group is the whole goal.
// `better`, where given, hears each plan shorter than those before as soon as its order is
// planned (one order may take many seconds on a large network); it returns false to stop.
// `limits.seconds` caps the search for a first plan; once it has one, it goes on to other orders
// only until `improve_seconds` from its start (the rest of the time may improve the plan by
// other means).
std::optional<TimedPlan> find_interleaved_plan(const ground::GroundTask& task, std::int64_t epsilon_units,
                                               const SequentialSearchLimits& limits,
                                               const std::function<bool(const TimedPlan&)>& better = {},
                                               double improve_seconds = std::numeric_limits<double>::infinity());

// Those actions in that order, each as early as the order allows: an event comes an ε after every
// earlier event it interferes with (so every state the order gives is kept), an execution an ε
// after the previous one of the same action. Durations are the encodings' (a duration read from
// fluents: as the order leaves them where the action starts). An action inside the one before it
// starts an ε after that one's start, the pair placed as early as both allow. A plan valid one
// action at a time stays valid, usually much shorter. Steps sorted by start time.
TimedPlan earliest_schedule(const ground::GroundTask& task, const SequentialPlan& plan, std::int64_t epsilon_units);

// The same for many orders of one task: the durations and atom touches, which take a pass over
// every action, are computed once (ordering goal groups schedules every pair of them).
class EarliestScheduler {
 public:
  EarliestScheduler(const ground::GroundTask& task, std::int64_t epsilon_units);
  TimedPlan schedule(const SequentialPlan& plan) const;

 private:
  // Each action's duration in units where it comes in `actions`.
  std::vector<std::int64_t> durations_of(const std::vector<ground::ActionId>& actions) const;

  const ground::GroundTask& task_;
  std::int64_t epsilon_units_;
  IdVector<ground::ActionId, ground::UnitDuration> durations_;
  IdVector<ground::HappeningId, std::vector<ground::AtomTouch>> touches_;
  IdVector<ground::HappeningId, std::vector<ground::FluentTouch>> fluent_touches_;
  bool state_durations_ = false;  // some duration is read from fluents
};

}  // namespace dartplan::solve
