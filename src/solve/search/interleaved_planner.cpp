#include "interleaved_planner.hpp"

#include <algorithm>
#include <chrono>
#include <set>

#include "dartplan/core/time_units.hpp"
#include "dartplan/ground/unit_durations.hpp"

#include "macro_task.hpp"
#include "relaxed_heuristic.hpp"
#include "timed_group_search.hpp"
#include "timeline.hpp"

namespace dartplan::solve::search {

bool interleavable(const ground::GroundTask& task) {
  const bool numeric = std::any_of(task.happenings.begin(), task.happenings.end(), [](const ground::Happening& h) {
    return !h.condition.numeric.empty() || !h.effects.numeric.empty();
  }) || std::any_of(task.actions.begin(), task.actions.end(), [](const ground::GroundAction& a) {
    return !a.invariant.numeric.empty() || a.duration.depends_on_state();
  }) || std::any_of(task.goal.begin(), task.goal.end(), [](const ground::Conjunction& g) { return !g.numeric.empty(); });
  const bool on_grid = std::all_of(task.timed_literals.begin(), task.timed_literals.end(),
                                   [](const ground::TimedInitialLiteral& til) { return on_unit_grid(til.time); });
  return MacroTask::searchable(task) && !numeric && task.goal.size() == 1 && on_grid;
}

std::optional<TimedPlan> interleaved_plan(const ground::GroundTask& task, const std::vector<ObjectGroup>& groups,
                                          std::int64_t epsilon_units, const InterleaveLimits& limits) {
  std::vector<std::size_t> order(groups.size());
  for (std::size_t g = 0; g < groups.size(); ++g) order[g] = g;
  return repaired_plan(task, groups, {}, order, epsilon_units, limits);
}

namespace {

std::set<pddl::ObjectId> objects_of(const std::vector<ObjectGroup>& groups) {
  std::set<pddl::ObjectId> out;
  for (const ObjectGroup& g : groups) {
    if (g.object) out.insert(*g.object);
  }
  return out;
}

// What one group plans with: its own actions (about its object) and the shared ones (about no
// group's object) whose objects all appear in its own actions (turnouts at the points a train
// can reach; a rescue engine, for the train it can be attached to), with the heuristics over
// them. A shared action about an object none of the group's own actions mentions (another
// train's rescue engine) is left to the groups it serves: on the paper suite's disrupted
// networks such engines' drives were 2000-6000 of a train's 3000-7000 actions, each heuristic
// call exploring them.
class GroupActions {
 public:
  GroupActions(const ground::GroundTask& task, const ObjectGroup& group, const std::set<pddl::ObjectId>& group_objects,
               const IdVector<ground::ActionId, ground::UnitDuration>& durations)
      : task_(task), group_(group), mentioned_(mentioned_by_own(task)),
        macros_(task,
                [&](ground::ActionId a) {
                  const std::vector<pddl::ObjectId>& args = task.action(a).args;
                  return own(a) || std::all_of(args.begin(), args.end(), [&](pddl::ObjectId o) {
                           return group_objects.count(o) == 0 && mentioned_[o.index()];
                         });
                },
                durations),
        heuristic_(macros_), remaining_(macros_) {}

  std::optional<std::vector<PlacedAction>> plan(const Timeline& timeline, std::int64_t not_before,
                                                const TimedGroupLimits& limits) {
    return plan_group(timeline, macros_, heuristic_, remaining_, group_.goals, not_before,
                      [&](ground::ActionId a) { return !own(a); }, limits);
  }

 private:
  bool own(ground::ActionId a) const {
    const std::vector<pddl::ObjectId>& args = task_.action(a).args;
    return !group_.object || std::find(args.begin(), args.end(), *group_.object) != args.end();
  }
  // By object index: whether one of the group's own actions has it as an argument. Every object,
  // where the group has no action of its own (its goals reached by shared actions alone).
  std::vector<bool> mentioned_by_own(const ground::GroundTask& task) const {
    std::vector<bool> out(task.problem->objects.size(), false);
    bool any = false;
    for (const ground::ActionId a : task.actions.ids()) {
      if (!own(a)) continue;
      any = true;
      for (const pddl::ObjectId o : task.action(a).args) out[o.index()] = true;
    }
    if (!any) out.assign(out.size(), true);
    return out;
  }

  const ground::GroundTask& task_;
  const ObjectGroup& group_;
  const std::vector<bool> mentioned_;
  const MacroTask macros_;
  RelaxedHeuristic heuristic_;
  RelaxedDuration remaining_;
};

TimedGroupLimits group_limits_of(const InterleaveLimits& limits) {
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(limits.seconds));
  return {deadline, limits.max_expansions_per_group, limits.interrupted, limits.cut_short};
}

// A later try gives up after this many expansions (measured on routes of 8-16 loops: those
// that get through from a later start do so within a few hundred).
constexpr std::size_t kLaterExpansions = 500;

// Shares the clock among the groups still to place where their expansions would not fit in it
// (the paper suite's 69-train p61: a third of the groups spend a first try of 3000 expansions
// failing to weave in, and the cap struck with 8 groups left): a group's tries from the start
// get at most half of its share of the time left, counted in expansions at the rate of this
// plan's so far; the tries from later starts keep theirs (bisecting them finds where the group
// fits at all). Where the time is ample nothing changes, and the plans do not depend on the
// clock.
class GroupPacer {
 public:
  // From now on, with `expanded` counting every try's expansions and the time the limits
  // give less what has passed since `since`.
  GroupPacer(const InterleaveLimits& limits, std::chrono::steady_clock::time_point since, const std::size_t& expanded)
      : enabled_(limits.share_the_clock), started_(std::chrono::steady_clock::now()),
        seconds_(limits.seconds - std::chrono::duration<double>(started_ - since).count()), expanded_(expanded) {}

  // The expansions of a first try of one of `groups_left`, at most `cap`.
  std::size_t first_try(std::size_t cap, std::size_t groups_left) const {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    if (!enabled_ || expanded_ == 0 || elapsed <= 0 || groups_left == 0) return cap;
    constexpr double kFirstTryShare = 0.5;
    const double affordable = kFirstTryShare * std::max(0.0, seconds_ - elapsed) / static_cast<double>(groups_left) *
                              (static_cast<double>(expanded_) / elapsed);
    if (affordable >= static_cast<double>(cap)) return cap;
    return std::min(cap, std::max(kLaterExpansions, static_cast<std::size_t>(affordable)));
  }

 private:
  bool enabled_;
  std::chrono::steady_clock::time_point started_;
  double seconds_;
  const std::size_t& expanded_;
};

}  // namespace

std::optional<std::vector<SequentialPlan>> solo_plans(const ground::GroundTask& task, const std::vector<ObjectGroup>& groups,
                                                     std::int64_t epsilon_units, const InterleaveLimits& limits) {
  const std::set<pddl::ObjectId> group_objects = objects_of(groups);
  TimedGroupLimits helpful = group_limits_of(limits);
  helpful.helpful_only = true;
  const Timeline empty(task, epsilon_units);
  const IdVector<ground::ActionId, ground::UnitDuration> durations = ground::unit_durations(task);
  std::vector<SequentialPlan> out;
  for (const ObjectGroup& group : groups) {
    const std::optional<std::vector<PlacedAction>> path =
        GroupActions(task, group, group_objects, durations).plan(empty, 0, helpful);
    if (!path) return std::nullopt;
    SequentialPlan& plan = out.emplace_back();
    for (const PlacedAction& p : *path) plan.actions.push_back(p.action);
  }
  return out;
}

std::optional<TimedPlan> repaired_plan(const ground::GroundTask& task, const std::vector<ObjectGroup>& groups,
                                       const std::vector<TimedStep>& kept, const std::vector<std::size_t>& replan,
                                       std::int64_t epsilon_units, const InterleaveLimits& limits) {
  const auto started = std::chrono::steady_clock::now();
  const std::set<pddl::ObjectId> group_objects = objects_of(groups);
  std::size_t expanded = 0;
  TimedGroupLimits group_limits = group_limits_of(limits);
  group_limits.expanded = &expanded;
  TimedGroupLimits helpful = group_limits;
  helpful.helpful_only = true;
  TimedGroupLimits later = helpful;
  later.max_expansions = std::min(later.max_expansions, kLaterExpansions);
  Timeline timeline(task, epsilon_units);
  for (const TimedStep& step : kept) timeline.place(step.action, step.start);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    if (std::find(replan.begin(), replan.end(), g) != replan.end()) continue;
    for (const ground::Literal& l : groups[g].goals) timeline.require_forever(l);
  }
  const IdVector<ground::ActionId, ground::UnitDuration> durations = ground::unit_durations(task);
  std::vector<std::int64_t> ends;  // when each group placed here finishes, in order
  const GroupPacer pacer(limits, started, expanded);  // after setting up the timeline
  for (std::size_t placed = 0; placed < replan.size(); ++placed) {
    const ObjectGroup& group = groups[replan[placed]];
    GroupActions actions(task, group, group_objects, durations);
    TimedGroupLimits first = helpful;
    first.max_expansions = pacer.first_try(helpful.max_expansions, replan.size() - placed);
    TimedGroupLimits every = group_limits;
    every.max_expansions = first.max_expansions;
    // Woven in from the start with helpful actions, which fail fast where the group cannot.
    std::optional<std::vector<PlacedAction>> path = actions.plan(timeline, 0, first);
    // Else from the end of a group placed before (a train that cannot cross the opposing
    // ones waits until they are through): the earliest such end that works, by bisection
    // (a later start has less in its way).
    if (!path) {
      std::vector<std::int64_t> starts;
      for (const std::int64_t e : ends) {
        if (e < timeline.end()) starts.push_back(e + epsilon_units);
      }
      std::sort(starts.begin(), starts.end());
      starts.erase(std::unique(starts.begin(), starts.end()), starts.end());
      std::size_t low = 0;
      std::size_t high = starts.size();
      while (low < high) {
        const std::size_t mid = low + (high - low) / 2;
        if (auto found = actions.plan(timeline, starts[mid], later)) {
          path = std::move(found);
          high = mid;
        } else {
          low = mid + 1;
        }
      }
    }
    // Else with every successor from the start (a fuse mended while a match burns), or after
    // everything.
    if (!path) path = actions.plan(timeline, 0, every);
    if (!path) path = actions.plan(timeline, timeline.end() + epsilon_units, group_limits);
    if (!path) return std::nullopt;
    std::int64_t end = 0;
    for (const PlacedAction& p : *path) {
      timeline.place(p.action, p.start);
      end = std::max(end, p.start + timeline.shape(p.action).duration);
    }
    ends.push_back(end);
    for (const ground::Literal& l : group.goals) timeline.require_forever(l);
  }
  if (!timeline.debts().empty()) return std::nullopt;  // a kept step lost what it needed
  return timeline.plan();
}

}  // namespace dartplan::solve::search
