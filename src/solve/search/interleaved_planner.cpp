#include "interleaved_planner.hpp"

#include <algorithm>
#include <chrono>
#include <set>

#include "macro_task.hpp"
#include "relaxed_heuristic.hpp"
#include "timed_group_search.hpp"
#include "timeline.hpp"

namespace dartplan::solve::search {

std::optional<TimedPlan> interleaved_plan(const ground::GroundTask& task, const std::vector<ObjectGroup>& groups,
                                          std::int64_t epsilon_units, const InterleaveLimits& limits) {
  std::vector<std::size_t> order(groups.size());
  for (std::size_t g = 0; g < groups.size(); ++g) order[g] = g;
  return repaired_plan(task, groups, {}, order, epsilon_units, limits);
}

std::optional<TimedPlan> repaired_plan(const ground::GroundTask& task, const std::vector<ObjectGroup>& groups,
                                       const std::vector<TimedStep>& kept, const std::vector<std::size_t>& replan,
                                       std::int64_t epsilon_units, const InterleaveLimits& limits) {
  std::set<pddl::ObjectId> group_objects;
  for (const ObjectGroup& g : groups) {
    if (g.object) group_objects.insert(*g.object);
  }
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(limits.seconds));
  const TimedGroupLimits group_limits{deadline, limits.max_expansions_per_group, limits.interrupted, limits.cut_short};
  Timeline timeline(task, epsilon_units);
  for (const TimedStep& step : kept) timeline.place(step.action, step.start);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    if (std::find(replan.begin(), replan.end(), g) != replan.end()) continue;
    for (const ground::Literal& l : groups[g].goals) timeline.require_forever(l);
  }
  for (const std::size_t g : replan) {
    const ObjectGroup& group = groups[g];
    // The group's own actions and the shared ones.
    const MacroTask macros(task, [&](ground::ActionId a) {
      bool other = false;
      for (const pddl::ObjectId o : task.action(a).args) {
        if (group.object && o == *group.object) return true;
        other = other || group_objects.count(o) != 0;
      }
      return !other;
    });
    RelaxedHeuristic heuristic(macros);
    RelaxedDuration remaining(macros);
    std::optional<std::vector<PlacedAction>> path =
        plan_group(timeline, macros, heuristic, remaining, group.goals, 0, group_limits);
    // Where it cannot weave in, it may still go after everything.
    if (!path) path = plan_group(timeline, macros, heuristic, remaining, group.goals, timeline.end() + epsilon_units, group_limits);
    if (!path) return std::nullopt;
    for (const PlacedAction& p : *path) timeline.place(p.action, p.start);
    for (const ground::Literal& l : group.goals) timeline.require_forever(l);
  }
  if (!timeline.debts().empty()) return std::nullopt;  // a kept step lost what it needed
  return timeline.plan();
}

}  // namespace dartplan::solve::search
