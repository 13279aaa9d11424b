#include "interleaved_planner.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <deque>
#include <exception>
#include <iterator>
#include <memory>
#include <optional>
#include <system_error>
#include <thread>

#include "dartplan/core/time_units.hpp"

#include "macro_task.hpp"
#include "group_estimates.hpp"
#include "group_focus.hpp"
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

void GroupPace::record(double seconds, bool after_everything) {
  (after_everything ? after_everything_ : woven_).add(seconds);
}

bool GroupPace::must_hurry(double seconds_left, std::size_t groups_left) const {
  if (woven_.groups == 0 && after_everything_.groups == 0) return false;
  // A group after everything takes from 0.01 to 0.25 s on p91, and the first ones, on an empty
  // line, the least: their mean is taken as if four more had taken half a woven group's time
  // (0.17 s against 0.4 s there), until they are many.
  constexpr double kAfterShareOfWoven = 0.5;
  constexpr double kPriorGroups = 4;
  constexpr double kMargin = 1.5;
  double seconds_each = after_everything_.mean();
  if (woven_.groups > 0) {
    seconds_each = (after_everything_.seconds + kPriorGroups * kAfterShareOfWoven * woven_.mean()) /
                   (static_cast<double>(after_everything_.groups) + kPriorGroups);
  }
  return seconds_left < kMargin * seconds_each * static_cast<double>(groups_left);
}

WeaveBasis::WeaveBasis(const ground::GroundTask& task, const std::vector<ObjectGroup>& groups, std::int64_t epsilon_units)
    : task_(task), epsilon_(epsilon_units), shapes_(std::make_shared<const ActionShapes>(task)),
      basis_(std::make_shared<const MacroTaskBasis>(task)), by_object_(task.problem->objects.size()),
      is_group_object_(task.problem->objects.size(), false) {
  for (const ObjectGroup& g : groups) {
    if (g.object) is_group_object_[g.object->index()] = true;
  }
  for (const ground::ActionId a : task.actions.ids()) {
    bool about_a_group = false;
    for (const pddl::ObjectId o : task.action(a).args) {
      if (!is_group_object_[o.index()]) continue;
      about_a_group = true;
      std::vector<ground::ActionId>& list = by_object_[o.index()];
      if (list.empty() || list.back() != a) list.push_back(a);  // an object twice in one action
    }
    if (!about_a_group) shared_.push_back(a);
  }
}

std::optional<TimedPlan> interleaved_plan(const WeaveBasis& basis, const std::vector<ObjectGroup>& groups,
                                          const InterleaveLimits& limits) {
  std::vector<std::size_t> order(groups.size());
  for (std::size_t g = 0; g < groups.size(); ++g) order[g] = g;
  return repaired_plan(basis, groups, {}, order, limits);
}

std::optional<TimedPlan> interleaved_plan(const ground::GroundTask& task, const std::vector<ObjectGroup>& groups,
                                          std::int64_t epsilon_units, const InterleaveLimits& limits) {
  return interleaved_plan(WeaveBasis(task, groups, epsilon_units), groups, limits);
}

namespace {

// What one group plans with: its own actions (about its object) and the shared ones (about no
// group's object) whose objects all appear in its own actions (turnouts at the points a train
// can reach; a rescue engine, for the train it can be attached to), with the heuristics over
// them. A shared action about an object none of the group's own actions mentions (another
// train's rescue engine) is left to the groups it serves: on the paper suite's disrupted
// networks such engines' drives were 2000-6000 of a train's 3000-7000 actions, each heuristic
// call exploring them. A group without an object (the whole goal) uses every action.
//
// A large group plans focused (group_focus.hpp: without the rescue engines its relaxed plan in
// the state the timeline ends in does not use), and with every action only in a last resort
// (plan_widely), where the focused ones find nothing.
class GroupActions {
 public:
  // Focused by the group's relaxed plan in the state the timeline ends in.
  GroupActions(const WeaveBasis& weave, const ObjectGroup& group, const Timeline& timeline)
      : task_(weave.task()), group_(group), all_(weave, actions_of(weave, group), group.goals) {
    if (!group.object || all_.macros.macros().size() < kFocusFrom) return;
    const std::vector<ground::ActionId> focus =
        focused_actions(all_.macros, *group.object, group.goals, state_at_end(timeline));
    if (!focus.empty()) focused_.emplace(weave, focus, group.goals);
  }

  std::optional<std::vector<PlacedAction>> plan(const Timeline& timeline, std::int64_t not_before,
                                                const TimedGroupLimits& limits) {
    return plan_with(focused_ ? *focused_ : all_, timeline, not_before, limits);
  }
  // Focused, and where that finds nothing within the limits, with every action.
  std::optional<std::vector<PlacedAction>> plan_widely(const Timeline& timeline, std::int64_t not_before,
                                                       const TimedGroupLimits& limits) {
    if (focused_) {
      if (auto path = plan_with(*focused_, timeline, not_before, limits)) return path;
      if (out_of_limits(limits)) return std::nullopt;
    }
    return plan_with(all_, timeline, not_before, limits);
  }

 private:
  // Below this many macros a heuristic call is cheap (a train's group on VL3: 1800), and the
  // focus, a first try that may fail, does not pay.
  static constexpr std::size_t kFocusFrom = 4096;

  struct Macros {
    Macros(const WeaveBasis& weave, const std::vector<ground::ActionId>& actions, const std::vector<ground::Literal>& goals)
        : macros(weave.task(), weave.macro_basis(), actions), estimates(macros, goals) {}
    const MacroTask macros;
    GroupEstimates estimates;
  };
  std::optional<std::vector<PlacedAction>> plan_with(Macros& m, const Timeline& timeline, std::int64_t not_before,
                                                     const TimedGroupLimits& limits) const {
    return plan_group(timeline, m.macros, m.estimates, not_before, [&](ground::ActionId a) { return !own(a); }, limits);
  }
  bool own(ground::ActionId a) const {
    const std::vector<pddl::ObjectId>& args = task_.action(a).args;
    return !group_.object || std::find(args.begin(), args.end(), *group_.object) != args.end();
  }

  static std::vector<ground::ActionId> actions_of(const WeaveBasis& weave, const ObjectGroup& group) {
    const ground::GroundTask& task = weave.task();
    if (!group.object) {
      std::vector<ground::ActionId> all;
      for (const ground::ActionId a : task.actions.ids()) all.push_back(a);
      return all;
    }
    const std::vector<ground::ActionId>& own = weave.about(*group.object);
    // By object index: whether one of the group's own actions has it as an argument. Every
    // object, where the group has no action of its own (its goals reached by shared actions
    // alone).
    std::vector<bool> mentioned(task.problem->objects.size(), own.empty());
    for (const ground::ActionId a : own) {
      for (const pddl::ObjectId o : task.action(a).args) mentioned[o.index()] = true;
    }
    std::vector<ground::ActionId> shared;
    for (const ground::ActionId a : weave.shared()) {
      const std::vector<pddl::ObjectId>& args = task.action(a).args;
      if (std::all_of(args.begin(), args.end(), [&](pddl::ObjectId o) { return mentioned[o.index()]; })) shared.push_back(a);
    }
    std::vector<ground::ActionId> out;
    out.reserve(own.size() + shared.size());
    std::merge(own.begin(), own.end(), shared.begin(), shared.end(), std::back_inserter(out));
    return out;
  }

  static State state_at_end(const Timeline& timeline) {
    const std::size_t atoms = timeline.task().atoms.size();
    State s((atoms + 63) / 64, 0);
    for (std::size_t a = 0; a < atoms; ++a) {
      if (timeline.value(ground::AtomId{a}, timeline.end())) set(s, ground::AtomId{a}, true);
    }
    return s;
  }

  const ground::GroundTask& task_;
  const ObjectGroup& group_;
  Macros all_;
  std::optional<Macros> focused_;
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
// fits at all). Where even so the groups left would not all be placed in time, a group goes
// after everything instead (GroupPace). Where the time is ample nothing changes, and the plans
// do not depend on the clock.
class GroupPacer {
 public:
  // From now on, with `expanded` counting every try's expansions and the time the limits
  // give less what has passed since `since`.
  GroupPacer(const InterleaveLimits& limits, std::chrono::steady_clock::time_point since, const std::size_t& expanded)
      : enabled_(limits.share_the_clock), started_(std::chrono::steady_clock::now()),
        seconds_(limits.seconds - std::chrono::duration<double>(started_ - since).count()), expanded_(expanded) {}

  // The expansions of a first try of one of `groups_left`, at most `cap`.
  std::size_t first_try(std::size_t cap, std::size_t groups_left) const {
    const double elapsed = seconds_since(started_);
    if (!enabled_ || expanded_ == 0 || elapsed <= 0 || groups_left == 0) return cap;
    constexpr double kFirstTryShare = 0.5;
    const double affordable = kFirstTryShare * std::max(0.0, seconds_ - elapsed) / static_cast<double>(groups_left) *
                              (static_cast<double>(expanded_) / elapsed);
    if (affordable >= static_cast<double>(cap)) return cap;
    return std::min(cap, std::max(kLaterExpansions, static_cast<std::size_t>(affordable)));
  }

  // Whether the next of `groups_left` goes after everything, not woven in.
  bool must_hurry(std::size_t groups_left) const {
    return enabled_ && pace_.must_hurry(seconds_ - seconds_since(started_), groups_left);
  }
  // When the next of `groups_left` stops trying to weave in and goes after everything: no
  // group weaves for longer than four times its share of the time left. On the paper suite's
  // disrupted VL1 p172 a broken-down train's group (22 k actions with the rescue engine's
  // drives, against 2-3 k for the others) spent 11 s failing to weave in, of the 20 s left
  // for 45 groups; after everything it took 2.8 s.
  std::chrono::steady_clock::time_point weaving_deadline(std::size_t groups_left) const {
    if (!enabled_ || groups_left == 0) return std::chrono::steady_clock::time_point::max();
    constexpr double kShares = 4;
    const double seconds = kShares * std::max(0.0, seconds_ - seconds_since(started_)) / static_cast<double>(groups_left);
    return std::chrono::steady_clock::now() +
           std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(seconds));
  }
  // A group placed in `seconds`, after everything or woven in.
  void placed(double seconds, bool after_everything) { pace_.record(seconds, after_everything); }

  static double seconds_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  }

 private:
  bool enabled_;
  std::chrono::steady_clock::time_point started_;
  double seconds_;
  const std::size_t& expanded_;
  GroupPace pace_;
};

// A path planned after everything, moved as early as it stays clear of everything placed. It
// falls into stretches, where one ends before the next begins (a train's drives); each moves to
// an ε after the latest placed event (write, touch, the last state a need covers, timed
// literals included) on any atom its happenings touch, but no further than the stretch before
// it moved (a stretch only waits longer for the next). Nothing placed touches a stretch's atoms
// from where it starts, so their states there are those at the timeline's end with the path's
// own writes before, as where it was planned; the gaps between stretches only grow. A train
// thus drives at once where the line is clear and waits at the end of a stretch for the rest.
// On the paper suite's VL3 nominal p98 the last 30 of 117 trains went after everything one
// after another, each waiting for the whole trip of the one before.
void move_to_earliest_clear(const Timeline& timeline, std::vector<PlacedAction>& path) {
  std::vector<std::size_t> order(path.size());
  for (std::size_t i = 0; i < path.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return path[a].start < path[b].start; });
  auto end_of = [&](std::size_t i) { return path[i].start + timeline.shape(path[i].action).duration; };
  std::optional<std::int64_t> shift;  // of the stretch before; never later than where planned
  for (std::size_t from = 0; from < order.size();) {
    std::size_t to = from;
    std::int64_t stretch_end = end_of(order[from]);
    while (to + 1 < order.size() && path[order[to + 1]].start <= stretch_end) stretch_end = std::max(stretch_end, end_of(order[++to]));
    std::int64_t clear_from = 0;
    for (std::size_t k = from; k <= to; ++k) {
      const ground::GroundAction& action = timeline.task().action(path[order[k]].action);
      for (const ground::HappeningId h : {action.start, action.end}) {
        for (const ground::AtomTouch& t : timeline.touches_of(h)) {
          const std::vector<std::int64_t>& events = timeline.event_times(t.atom);
          if (!events.empty()) clear_from = std::max(clear_from, events.back() + timeline.epsilon());
        }
        if (!action.durative) break;
      }
    }
    const std::int64_t wanted = clear_from - path[order[from]].start;
    shift = std::min<std::int64_t>(0, shift ? std::max(*shift, wanted) : wanted);
    for (std::size_t k = from; k <= to; ++k) path[order[k]].start += *shift;
    from = to + 1;
  }
}

// The starts after the ends of the groups placed before that lie inside the timeline, in order.
std::vector<std::int64_t> later_starts(const std::vector<std::int64_t>& ends, std::int64_t timeline_end, std::int64_t epsilon_units) {
  std::vector<std::int64_t> starts;
  for (const std::int64_t e : ends) {
    if (e < timeline_end) starts.push_back(e + epsilon_units);
  }
  std::sort(starts.begin(), starts.end());
  starts.erase(std::unique(starts.begin(), starts.end()), starts.end());
  return starts;
}

// The group's plan from the earliest of `starts` that works, by bisection (a later start has
// less in its way).
std::optional<std::vector<PlacedAction>> from_earliest_start(GroupActions& actions, const Timeline& timeline,
                                                             const std::vector<std::int64_t>& starts,
                                                             const TimedGroupLimits& limits) {
  std::optional<std::vector<PlacedAction>> path;
  std::size_t low = 0;
  std::size_t high = starts.size();
  while (low < high) {
    const std::size_t mid = low + (high - low) / 2;
    if (auto found = actions.plan(timeline, starts[mid], limits)) {
      path = std::move(found);
      high = mid;
    } else {
      low = mid + 1;
    }
  }
  return path;
}

// The group woven in from the start (`first`), else from the earliest of the later `starts`
// that works (`later`). With `in_parallel` the later starts are tried on a thread of their own
// (with the group's actions set up again: their caches are not shared) while the first try
// runs, and abandoned once it succeeds: the same answer, in the time of the longer of the two
// rather than their sum. On the paper suite's VL2 p81 two thirds of the 93 groups fail the
// first try (about 300 ms each) and then take some 400 ms from a later start.
std::optional<std::vector<PlacedAction>> from_start_or_later(const WeaveBasis& weave, const ObjectGroup& group,
                                                             GroupActions& actions, const Timeline& timeline,
                                                             const std::vector<std::int64_t>& starts,
                                                             const TimedGroupLimits& first, const TimedGroupLimits& later,
                                                             bool in_parallel) {
  if (!in_parallel || starts.empty()) {
    std::optional<std::vector<PlacedAction>> path = actions.plan(timeline, 0, first);
    if (!path) path = from_earliest_start(actions, timeline, starts, later);
    return path;
  }
  std::atomic<bool> abandon{false};
  bool later_cut = false;
  // The later starts' expansions count even where they were abandoned: the pacer's rate is
  // then both threads', and the first try may take the time the later ones run beside it.
  std::size_t later_expanded = 0;
  TimedGroupLimits beside = later;
  beside.abandoned = &abandon;
  beside.cut_short = &later_cut;
  beside.expanded = &later_expanded;
  std::optional<std::vector<PlacedAction>> later_path;
  std::exception_ptr later_error;
  std::thread thread;
  try {
    thread = std::thread([&] {
      try {
        GroupActions own(weave, group, timeline);
        later_path = from_earliest_start(own, timeline, starts, beside);
      } catch (...) {
        later_error = std::current_exception();
      }
    });
  } catch (const std::system_error&) {  // no thread to be had (an address-space limit): one at a time
    return from_start_or_later(weave, group, actions, timeline, starts, first, later, false);
  }
  std::optional<std::vector<PlacedAction>> path;
  try {
    path = actions.plan(timeline, 0, first);
  } catch (...) {
    abandon = true;
    thread.join();
    throw;
  }
  if (path) abandon = true;
  thread.join();
  if (first.expanded != nullptr) *first.expanded += later_expanded;
  if (path) return path;
  if (later_error) std::rethrow_exception(later_error);
  if (later_cut && first.cut_short != nullptr) *first.cut_short = true;
  return later_path;
}

}  // namespace

std::optional<std::vector<SequentialPlan>> solo_plans(const ground::GroundTask& task, const std::vector<ObjectGroup>& groups,
                                                     std::int64_t epsilon_units, const InterleaveLimits& limits) {
  return solo_plans(WeaveBasis(task, groups, epsilon_units), groups, limits);
}

std::optional<std::vector<SequentialPlan>> solo_plans(const WeaveBasis& weave, const std::vector<ObjectGroup>& groups,
                                                     const InterleaveLimits& limits) {
  TimedGroupLimits helpful = group_limits_of(limits);
  helpful.helpful_only = true;
  const Timeline empty = weave.timeline();
  // Each group's plan is its own: the threads take the next group not taken yet.
  std::vector<std::optional<SequentialPlan>> plans(groups.size());
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::array<bool, 2> cut_short{false, false};
  std::exception_ptr helper_error;
  auto work = [&](std::size_t worker) {
    TimedGroupLimits own = helpful;
    own.cut_short = &cut_short[worker];
    own.abandoned = &failed;  // one group without a plan is no solo plans at all
    for (std::size_t g = next++; g < groups.size() && !failed; g = next++) {
      const std::optional<std::vector<PlacedAction>> path = GroupActions(weave, groups[g], empty).plan_widely(empty, 0, own);
      if (!path) {
        failed = true;
        return;
      }
      SequentialPlan& plan = plans[g].emplace();
      for (const PlacedAction& p : *path) plan.actions.push_back(p.action);
    }
  };
  std::optional<std::thread> helper;
  if (limits.two_threads) {
    try {
      helper.emplace([&] {
        try {
          work(1);
        } catch (...) {
          helper_error = std::current_exception();
          failed = true;
        }
      });
    } catch (const std::system_error&) {  // no thread to be had: this one takes every group
      helper.reset();
    }
  }
  try {
    work(0);
  } catch (...) {
    failed = true;
    if (helper) helper->join();
    throw;
  }
  if (helper) helper->join();
  if (helper_error) std::rethrow_exception(helper_error);
  if (limits.cut_short != nullptr && (cut_short[0] || cut_short[1])) *limits.cut_short = true;
  if (failed) return std::nullopt;
  std::vector<SequentialPlan> out;
  out.reserve(plans.size());
  for (std::optional<SequentialPlan>& plan : plans) out.push_back(std::move(*plan));
  return out;
}

std::optional<TimedPlan> repaired_plan(const ground::GroundTask& task, const std::vector<ObjectGroup>& groups,
                                       const std::vector<TimedStep>& kept, const std::vector<std::size_t>& replan,
                                       std::int64_t epsilon_units, const InterleaveLimits& limits) {
  return repaired_plan(WeaveBasis(task, groups, epsilon_units), groups, kept, replan, limits);
}

std::optional<TimedPlan> repaired_plan(const WeaveBasis& weave, const std::vector<ObjectGroup>& groups,
                                       const std::vector<TimedStep>& kept, const std::vector<std::size_t>& replan,
                                       const InterleaveLimits& limits) {
  const auto started = std::chrono::steady_clock::now();
  const std::int64_t epsilon_units = weave.epsilon();
  std::size_t expanded = 0;
  TimedGroupLimits group_limits = group_limits_of(limits);
  group_limits.expanded = &expanded;
  TimedGroupLimits helpful = group_limits;
  helpful.helpful_only = true;
  TimedGroupLimits later = helpful;
  later.max_expansions = std::min(later.max_expansions, kLaterExpansions);
  // A group placed after everything, in a hurry or as the last resort, may search into the
  // grace: where the clock strikes while a group tries to weave in (disrupted VL3 p191: the pace
  // saw time for the last 2 groups, the first spent it weaving), the order still gets its plan.
  TimedGroupLimits after_everything = group_limits;
  if (limits.share_the_clock) {
    after_everything.deadline += std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(std::max(0.0, limits.grace_seconds)));
  }
  Timeline timeline = weave.timeline();
  for (const TimedStep& step : kept) timeline.place(step.action, step.start);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    if (std::find(replan.begin(), replan.end(), g) != replan.end()) continue;
    for (const ground::Literal& l : groups[g].goals) timeline.require_forever(l);
  }
  std::vector<std::int64_t> ends;  // when each group placed here finishes, in order
  GroupPacer pacer(limits, started, expanded);  // after setting up the timeline
  // A group that finds no plan goes to the back of the queue: the groups after it may be what
  // stands in its way (a train not planned yet stays where it is, on the only way through).
  // The order fails when every group left has failed since the last one was placed, or when the
  // limits stop it.
  std::deque<std::size_t> queue(replan.begin(), replan.end());
  std::size_t failed_in_a_row = 0;
  while (!queue.empty()) {
    const auto group_started = std::chrono::steady_clock::now();
    const ObjectGroup& group = groups[queue.front()];
    const std::size_t groups_left = queue.size();
    GroupActions actions(weave, group, timeline);
    // In a hurry, after everything; where that fails (the way is shut for good by a group that
    // stays at its goal), or with time to spare, woven in.
    std::optional<std::vector<PlacedAction>> path;
    bool placed_after_everything = false;
    const bool hurried = pacer.must_hurry(groups_left);
    if (hurried) {
      path = actions.plan(timeline, timeline.end() + epsilon_units, after_everything);
      placed_after_everything = path.has_value();
    }
    if (!path) {
      const auto weaving_deadline = std::min(group_limits.deadline, pacer.weaving_deadline(groups_left));
      TimedGroupLimits first = helpful;
      first.max_expansions = pacer.first_try(helpful.max_expansions, groups_left);
      first.deadline = weaving_deadline;
      TimedGroupLimits later_here = later;
      later_here.deadline = weaving_deadline;
      TimedGroupLimits every = group_limits;
      every.max_expansions = first.max_expansions;
      every.deadline = weaving_deadline;
      // Woven in from the start with helpful actions, which fail fast where the group cannot;
      // else from the end of a group placed before (a train that cannot cross the opposing ones
      // waits until they are through): the earliest such end that works.
      path = from_start_or_later(weave, group, actions, timeline, later_starts(ends, timeline.end(), epsilon_units), first,
                                 later_here, limits.two_threads);
      // Else with every successor from the start (a fuse mended while a match burns), or after
      // everything.
      if (!path) path = actions.plan(timeline, 0, every);
      if (!path) {
        path = actions.plan_widely(timeline, timeline.end() + epsilon_units, after_everything);
        placed_after_everything = path.has_value();
      }
    }
    if (placed_after_everything) move_to_earliest_clear(timeline, *path);
    const std::size_t g = queue.front();
    queue.pop_front();
    if (!path) {
      if (out_of_limits(after_everything) || ++failed_in_a_row > queue.size()) return std::nullopt;
      queue.push_back(g);
      continue;
    }
    failed_in_a_row = 0;
    pacer.placed(GroupPacer::seconds_since(group_started), hurried);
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
