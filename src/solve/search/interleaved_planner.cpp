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
  std::set<pddl::ObjectId> group_objects;
  for (const ObjectGroup& g : groups) {
    if (g.object) group_objects.insert(*g.object);
  }
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(limits.seconds));
  const TimedGroupLimits group_limits{deadline, limits.max_expansions_per_group, limits.interrupted};
  Timeline timeline(task, epsilon_units);
  for (const ObjectGroup& group : groups) {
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
  return timeline.plan();
}

}  // namespace dartplan::solve::search
