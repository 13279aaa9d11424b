#include "dartplan/solve/sequential_search.hpp"

#include <algorithm>
#include <chrono>
#include <thread>

#include "dartplan/core/time_units.hpp"

#include "goal_groups.hpp"
#include "greedy_search.hpp"
#include "interleaved_planner.hpp"
#include "macro_task.hpp"
#include "relaxed_heuristic.hpp"

namespace dartplan::solve {

using search::GreedyLimits;
using search::Guidance;
using search::MacroId;

namespace {

// A group's timed search gives up after this many expansions (measured on routes of 3-8 loops:
// the groups that weave in do so within a few hundred; the others are planned after everything).
constexpr std::size_t kExpansionsPerGroup = 3000;
// How far the whole goal's expansions may be doubled where no order planned (timed literals).
constexpr std::size_t kMostWholeGoalScale = 64;

// What a generated state costs: computing its estimate walks the task's atoms and actions, and
// tests each numeric start condition in exact arithmetic, about ten units each (measured on IPC
// rovers-time 3: 40 k states a second at 44 atoms, 80 actions and 80 numeric conditions).
constexpr std::uint64_t kUnitsPerNumericFact = 10;
search::WorkBudget work_share(const search::MacroTask& macros, std::uint64_t work) {
  const std::uint64_t numeric_facts = macros.relaxed_facts() - macros.task().atoms.size();
  return {work, std::max<std::uint64_t>(1, macros.task().atoms.size() + macros.macros().size() +
                                               kUnitsPerNumericFact * numeric_facts)};
}

std::chrono::steady_clock::time_point cap_of(const SequentialSearchLimits& limits) {
  return std::chrono::steady_clock::now() +
         std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(limits.seconds));
}

// All goals at once with a quarter of the work; then, where the goal is one conjunction, goal
// group after goal group (goal_groups.hpp) with the rest. Where all goals at once get through
// (the published instances) they do so with a small part of that quarter; where they do not
// (trains meeting on a line), the groups need the work: a train that must let another pass
// before it can go costs a failed try.
std::optional<SequentialPlan> run(const ground::GroundTask& task, const SequentialSearchLimits& limits) {
  const search::MacroTask macros = search::MacroTask::with_envelopes(task, limits.epsilon_units);
  search::RelaxedHeuristic heuristic(macros);
  const auto cap = cap_of(limits);
  search::WorkBudget all_goals = work_share(macros, limits.work / 4);
  auto with = [&](search::WorkBudget& work) {
    return GreedyLimits{cap, limits.max_states, limits.interrupted, &work, limits.cut_short};
  };
  const search::State initial = macros.initial_state();
  if (auto plan = search::greedy_search(macros, heuristic, initial, task.goal, Guidance::kAdditive, with(all_goals))) {
    return macros.without_useless_actions(*plan);
  }
  if (task.goal.size() != 1) return std::nullopt;
  std::vector<search::ObjectGroup> groups = search::goal_groups(task, task.goal.front());
  if (groups.size() < 2) return std::nullopt;
  // Groups that get in each other's way least go one after another (trains heading the same
  // way follow each other, once rescheduled) — where each group's plan on its own moves only
  // its own object (vehicles with depots of their own). Where they stand in each other's way
  // from the start (trains queued on one track), the goal's own order, which is usually the
  // order they stand in, is kept. The solo plans get a quarter of the work.
  search::WorkBudget solo_work = work_share(macros, limits.work / 4);
  if (const auto solo = search::separable_solo_plans(macros, heuristic, groups, initial, with(solo_work))) {
    std::vector<SequentialPlan> sequences;
    for (const std::vector<MacroId>& plan : *solo) sequences.push_back(macros.actions(plan));
    std::vector<search::ObjectGroup> reordered;
    for (const std::size_t g : search::least_interfering_order(task, sequences)) reordered.push_back(groups[g]);
    groups = std::move(reordered);
  }
  search::WorkBudget rest = work_share(macros, limits.work / 2 + solo_work.left + all_goals.left);
  const auto whole = search::group_after_group(macros, heuristic, groups, initial, with(rest));
  if (!whole || !macros.reaches(*whole, task.goal)) return std::nullopt;
  return macros.without_useless_actions(*whole);
}

}  // namespace

std::vector<ground::FeatureSupport> search_features() {
  using ground::TaskFeature;
  return {{TaskFeature::kDurationInequalities, "shortest duration"},
          {TaskFeature::kTimedInitialLiterals, "the interleaving search: literals are fixed happenings of its timeline"},
          {TaskFeature::kNumericFluents,
           "each state holds the values the conditions read; the heuristic sees which updates can make a comparison "
           "true: IPC rovers-time, zenotravel-time"},
          {TaskFeature::kStateDurations, "read where the action starts; at-end constraints on them the grounder refuses"},
          {TaskFeature::kRequiredConcurrency,
           "an action needing what only holds while another runs goes inside it, as an envelope: IPC turn-and-open, "
           "match-cellar; the interleaving search places an action while another runs",
           true}};
}

std::optional<SequentialPlan> find_sequential_plan(const ground::GroundTask& task, const SequentialSearchLimits& limits) {
  // Its plans are sequences scheduled afterwards: a timed literal's time is not in them.
  if (!search::MacroTask::searchable(task) || !task.timed_literals.empty() || task.goal.empty()) return std::nullopt;
  return run(task, limits);
}

std::optional<TimedPlan> find_interleaved_plan(const ground::GroundTask& task, std::int64_t epsilon_units,
                                               const SequentialSearchLimits& limits,
                                               const std::function<bool(const TimedPlan&)>& better,
                                               double improve_seconds) {
  if (!search::interleavable(task)) return std::nullopt;
  const std::vector<search::ObjectGroup> groups = search::goal_groups(task, task.goal.front());
  // With timed literals this is the only search that sees time: the whole goal as one group is
  // tried first (a group's own actions may not reach its goal where objects share a vehicle).
  std::vector<std::vector<search::ObjectGroup>> orders;
  if (!task.timed_literals.empty()) orders.push_back({search::ObjectGroup{std::nullopt, task.goal.front().literals}});
  if (groups.size() < 2 && orders.empty()) return std::nullopt;
  // Which group goes first matters as in any prioritized planning: the order in which the
  // groups' solo plans get in each other's way least (followers together), reversed, then as
  // it is, then the goal's order; the shortest plan wins. Measured (single runs) on routes of
  // 8-16 loops and 8-64 trains: the first two are within 6% of each other, the reversed one
  // planned 2-5 times faster (16 x 64: 9 s against 51 s, and shorter), the goal's order (trains
  // of alternate directions) is much the worst and slowest. With the clock short, the first is
  // what counts. Each order is planned to its end (its expansions per group bound it), so the
  // answer does not depend on the clock unless the cap strikes.
  const auto started = std::chrono::steady_clock::now();
  const auto cap = cap_of(limits);
  const bool two_threads = std::thread::hardware_concurrency() > 1;
  std::optional<TimedPlan> best;
  auto left = [&] {
    const double seconds = std::chrono::duration<double>(cap - std::chrono::steady_clock::now()).count();
    if (!best) return seconds;
    return std::min(seconds, improve_seconds - std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  };
  // Set up once for the solo plans and every order of the same groups (on the paper suite's VL3
  // it took 1.4 s each), and once for the whole goal as one group.
  std::optional<search::WeaveBasis> by_groups;
  std::optional<search::WeaveBasis> whole_goal;
  auto basis_of = [&](const std::vector<search::ObjectGroup>& order) -> const search::WeaveBasis& {
    std::optional<search::WeaveBasis>& basis = order.size() == 1 && !order.front().object ? whole_goal : by_groups;
    if (!basis) basis.emplace(task, order, epsilon_units);
    return *basis;
  };
  if (groups.size() >= 2) {
    const search::InterleaveLimits solo_limits{left(), kExpansionsPerGroup, limits.interrupted, limits.cut_short, false, two_threads};
    if (const auto solo = search::solo_plans(basis_of(groups), groups, solo_limits)) {
      std::vector<search::ObjectGroup> ordered;
      for (const std::size_t g : search::least_interfering_order(task, *solo)) ordered.push_back(groups[g]);
      orders.emplace_back(ordered.rbegin(), ordered.rend());
      orders.push_back(std::move(ordered));
    }
    orders.push_back(groups);
  }
  // The whole goal as one group has a group's expansions per goal literal, and, if no order
  // planned, twice as many again and again while the cap allows: IPC satellite with time windows
  // 4 and 5 (8 and 9 images to send within the windows) need about twice that per literal.
  const auto plan_order = [&](const std::vector<search::ObjectGroup>& order, std::size_t scale) {
    const bool whole = order.size() == 1 && !order.front().object;
    const std::size_t expansions = kExpansionsPerGroup * (whole ? scale * std::max<std::size_t>(1, order.front().goals.size()) : 1);
    std::optional<TimedPlan> plan = search::interleaved_plan(
        basis_of(order), order,
        {left(), expansions, limits.interrupted, limits.cut_short, true, two_threads, limits.grace_seconds});
    if (plan && (!best || plan->makespan < best->makespan)) {
      best = std::move(plan);
      return !better || better(*best);
    }
    return true;
  };
  for (std::size_t i = 0; i < orders.size() && left() > 0; ++i) {
    if (!plan_order(orders[i], 1)) return best;
  }
  if (!task.timed_literals.empty()) {
    for (std::size_t scale = 2; !best && left() > 0 && scale <= kMostWholeGoalScale; scale *= 2) (void)plan_order(orders.front(), scale);
  }
  return best;
}

}  // namespace dartplan::solve
