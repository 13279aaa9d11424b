#include "dartplan/solve/sequential_search.hpp"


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

// All goals at once for half the time; then, where the goal is one conjunction, goal group
// after goal group (goal_groups.hpp) in the rest.
std::optional<std::vector<ground::ActionId>> run(const ground::GroundTask& task, const SequentialSearchLimits& limits) {
  const search::MacroTask macros(task);
  search::RelaxedHeuristic heuristic(macros);
  const auto start = std::chrono::steady_clock::now();
  const auto deadline = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                    std::chrono::duration<double>(limits.seconds));
  auto until = [&](std::chrono::steady_clock::time_point t) { return GreedyLimits{t, limits.max_states, limits.interrupted}; };
  const search::State initial = macros.initial_state();
  if (auto plan = search::greedy_search(macros, heuristic, initial, task.goal, Guidance::kAdditive,
                                        until(start + (deadline - start) / 2))) {
    return macros.without_useless_actions(*plan);
  }
  if (task.goal.size() != 1) return std::nullopt;
  std::vector<search::ObjectGroup> groups = search::goal_groups(task, task.goal.front());
  if (groups.size() < 2) return std::nullopt;
  // Groups that get in each other's way least go one after another (trains heading the same
  // way follow each other, once rescheduled) — where each group's plan on its own moves only
  // its own object (vehicles with depots of their own). Where they stand in each other's way
  // from the start (trains queued on one track), the goal's own order, which is usually the
  // order they stand in, is kept. The solo plans get at most half of the time left.
  const auto now = std::chrono::steady_clock::now();
  if (const auto solo = search::separable_solo_plans(macros, heuristic, groups, initial, until(now + (deadline - now) / 2))) {
    std::vector<search::ObjectGroup> reordered;
    for (const std::size_t g : search::least_interfering_order(macros, *solo)) reordered.push_back(groups[g]);
    groups = std::move(reordered);
  }
  const auto whole = search::group_after_group(macros, heuristic, groups, initial, until(deadline));
  if (!whole || !macros.reaches(*whole, task.goal)) return std::nullopt;
  return macros.without_useless_actions(*whole);
}

}  // namespace

std::optional<std::vector<ground::ActionId>> find_sequential_plan(const ground::GroundTask& task,
                                                                   const SequentialSearchLimits& limits) {
  if (!search::MacroTask::searchable(task) || task.goal.empty()) return std::nullopt;
  return run(task, limits);
}

std::optional<TimedPlan> find_interleaved_plan(const ground::GroundTask& task, std::int64_t epsilon_units,
                                               const SequentialSearchLimits& limits) {
  if (!search::MacroTask::searchable(task) || task.goal.size() != 1) return std::nullopt;
  const std::vector<search::ObjectGroup> groups = search::goal_groups(task, task.goal.front());
  if (groups.size() < 2) return std::nullopt;
  // Which group goes first matters as in any prioritized planning: the goal's order, the
  // order in which the groups' solo plans get in each other's way least (followers together),
  // and that one reversed; the shortest plan wins.
  const auto start = std::chrono::steady_clock::now();
  auto left = [&] { return limits.seconds - std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  std::vector<std::vector<search::ObjectGroup>> orders{groups};
  {
    const search::MacroTask macros(task);
    search::RelaxedHeuristic heuristic(macros);
    const auto until = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                   std::chrono::duration<double>(limits.seconds / 4));
    if (const auto solo = search::separable_solo_plans(macros, heuristic, groups, macros.initial_state(),
                                                       {until, limits.max_states, limits.interrupted})) {
      std::vector<search::ObjectGroup>& ordered = orders.emplace_back();
      for (const std::size_t g : search::least_interfering_order(macros, *solo)) ordered.push_back(groups[g]);
      orders.emplace_back(ordered.rbegin(), ordered.rend());
    }
  }
  std::optional<TimedPlan> best;
  for (std::size_t i = 0; i < orders.size() && left() > 0; ++i) {
    const double share = left() / static_cast<double>(orders.size() - i);
    std::optional<TimedPlan> plan =
        search::interleaved_plan(task, orders[i], epsilon_units, {share, kExpansionsPerGroup, limits.interrupted});
    if (plan && (!best || plan->makespan < best->makespan)) best = std::move(plan);
  }
  return best;
}

}  // namespace dartplan::solve
