#pragma once

// Prioritized planning of goal groups into one timeline: each group (a train's goals, say) in
// turn plans its own actions around the fixed, timed happenings of the groups before it
// (timed_group_search.hpp), so that trains meet and pass at loops instead of running one after
// another. A group uses the actions about its own object and those about no group's object
// (turnouts, rescue engines); objects not planned yet stay where they are.

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "dartplan/ground/ground_task.hpp"
#include "dartplan/solve/sequential_search.hpp"
#include "dartplan/solve/timed_plan.hpp"
#include "goal_groups.hpp"
#include "macro_task.hpp"
#include "timeline.hpp"

namespace dartplan::solve::search {

// Whether the timeline can hold the task: atoms only (fluents, and durations read from them, are
// the sequential search's), no conditional effects, one goal disjunct, timed literals on the
// unit grid. interleaved_plan and repaired_plan take nothing else.
bool interleavable(const ground::GroundTask& task);

struct InterleaveLimits {
  double seconds = 10;  // a cap: the expansions decide where it does not strike
  std::size_t max_expansions_per_group = 20'000;
  const std::atomic<bool>* interrupted = nullptr;
  bool* cut_short = nullptr;  // set when the cap struck
  // Share the cap among the groups where their expansions would not fit in it, and place the
  // groups after everything where even so they would not all be placed (a first plan: a plan
  // whose last groups are cut short is worse than any plan); see GroupPacer and GroupPace.
  bool share_the_clock = false;
  // Use a second thread: a group's later starts are tried beside its try from the start, and
  // the solo plans are found two at a time (interleaved_planner.cpp). The same plans where the
  // clock does not strike, sooner where a second core is free.
  bool two_threads = false;
  // With share_the_clock: how long past `seconds` a group placed after everything (in a hurry,
  // or as the last resort where weaving in failed) may still search: where the pace misjudged
  // the last few, or the clock struck while one tried to weave in, the plan is kept.
  double grace_seconds = 0;
};

// How long the groups of one plan took to place so far, woven in or after everything; and
// whether the groups left must go after everything to be placed before the clock strikes. A
// group placed after everything meets no other (trains on a line left to themselves) and is
// found much faster: on the paper suite's VL3 p91, of 107 trains, the weave placed 90 in the 47 s
// its cap gave, at 0.4 s each, with many failed tries; after everything, 0.17 s each. It hurries
// where the groups left, at the pace of those placed after everything (else of the woven ones,
// slower), would not fit in the time left with a half to spare; with time to spare again it
// weaves again.
class GroupPace {
 public:
  void record(double seconds, bool after_everything);
  bool must_hurry(double seconds_left, std::size_t groups_left) const;

 private:
  struct Tally {
    double seconds = 0;
    std::size_t groups = 0;
    void add(double s) {
      seconds += s;
      ++groups;
    }
    double mean() const { return seconds / static_cast<double>(groups); }
  };
  Tally woven_;
  Tally after_everything_;
};

// What every plan of one task's goal groups is woven from, set up once for a weave's solo plans
// and orders and for large-neighbourhood search's repairs (on the paper suite's VL3, 175 k
// actions, it took 1.4 s, done again for each order and each repair, whose limit is 0.25 s):
// the actions' shapes for the timelines, the macro tasks' basis, and the actions by group
// object: those with it as an argument, and the shared ones, about no group's object.
class WeaveBasis {
 public:
  WeaveBasis(const ground::GroundTask& task, const std::vector<ObjectGroup>& groups, std::int64_t epsilon_units);

  const ground::GroundTask& task() const { return task_; }
  std::int64_t epsilon() const { return epsilon_; }
  const std::shared_ptr<const MacroTaskBasis>& macro_basis() const { return basis_; }
  // An empty timeline of the task.
  Timeline timeline() const { return Timeline(task_, shapes_, epsilon_); }
  // The actions with the object (a group's) as an argument, in id order.
  const std::vector<ground::ActionId>& about(pddl::ObjectId object) const { return by_object_[object.index()]; }
  // The actions about no group's object, in id order.
  const std::vector<ground::ActionId>& shared() const { return shared_; }

 private:
  const ground::GroundTask& task_;
  std::int64_t epsilon_;
  std::shared_ptr<const ActionShapes> shapes_;
  std::shared_ptr<const MacroTaskBasis> basis_;
  std::vector<std::vector<ground::ActionId>> by_object_;  // by object index; group objects only
  std::vector<bool> is_group_object_;
  std::vector<ground::ActionId> shared_;
};

// The groups planned in this order; nullopt if one of them finds no plan within the limits
// (even after everything planned before it).
std::optional<TimedPlan> interleaved_plan(const WeaveBasis& basis, const std::vector<ObjectGroup>& groups,
                                          const InterleaveLimits& limits);
std::optional<TimedPlan> interleaved_plan(const ground::GroundTask& task, const std::vector<ObjectGroup>& groups,
                                          std::int64_t epsilon_units, const InterleaveLimits& limits);

// Each group's own plan as if it were alone (the other groups' objects staying where they
// are), found by helpful actions alone, in order; nullopt if one has none within the limits.
std::optional<std::vector<SequentialPlan>> solo_plans(const WeaveBasis& basis, const std::vector<ObjectGroup>& groups,
                                                     const InterleaveLimits& limits);
std::optional<std::vector<SequentialPlan>> solo_plans(const ground::GroundTask& task, const std::vector<ObjectGroup>& groups,
                                                     std::int64_t epsilon_units, const InterleaveLimits& limits);

// A plan repaired the way MAPF-LNS repairs one: the `kept` steps (of a plan of this task) stay
// where they are, the goals of every group not in `replan` are required, and the groups
// `replan` (indices into `groups`, in that order) are planned again around them; nullopt if one
// finds no plan within the limits. What a kept step needs and no kept step gives (a point a
// replanned train held) the replanned groups must give in time.
std::optional<TimedPlan> repaired_plan(const WeaveBasis& basis, const std::vector<ObjectGroup>& groups,
                                       const std::vector<TimedStep>& kept, const std::vector<std::size_t>& replan,
                                       const InterleaveLimits& limits);
std::optional<TimedPlan> repaired_plan(const ground::GroundTask& task, const std::vector<ObjectGroup>& groups,
                                       const std::vector<TimedStep>& kept, const std::vector<std::size_t>& replan,
                                       std::int64_t epsilon_units, const InterleaveLimits& limits);

}  // namespace dartplan::solve::search
