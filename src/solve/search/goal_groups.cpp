#include "goal_groups.hpp"

#include <algorithm>
#include <deque>
#include <map>

#include "dartplan/solve/sequential_search.hpp"

namespace dartplan::solve::search {

std::vector<ObjectGroup> goal_groups(const ground::GroundTask& task, const ground::Conjunction& goal) {
  std::vector<ObjectGroup> groups;
  std::map<std::optional<pddl::ObjectId>, std::size_t> group_of;
  for (const ground::Literal& l : goal.literals) {
    const ground::GroundAtom& atom = task.atom(l.atom);
    const std::optional<pddl::ObjectId> key = atom.args.empty() ? std::nullopt : std::optional(atom.args.front());
    const auto [it, fresh] = group_of.emplace(key, groups.size());
    if (fresh) groups.push_back({key, {}});
    groups[it->second].goals.push_back(l);
  }
  return groups;
}

std::optional<std::vector<std::vector<MacroId>>> separable_solo_plans(const MacroTask& task, RelaxedHeuristic& heuristic,
                                                                       const std::vector<ObjectGroup>& groups,
                                                                       const State& initial, const GreedyLimits& limits) {
  std::map<pddl::ObjectId, std::size_t> group_of;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    if (groups[g].object) group_of.emplace(*groups[g].object, g);
  }
  std::vector<std::vector<MacroId>> out;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const std::vector<ground::Conjunction> goals{ground::Conjunction{groups[g].goals, {}, {}}};
    std::optional<std::vector<MacroId>> plan =
        greedy_search(task, heuristic, initial, goals, Guidance::kHelpfulActionsOnly, limits);
    if (!plan) return std::nullopt;
    for (const MacroId m : *plan) {
      const ground::GroundAction& action = task.task().action(task.macro(m).action);
      if (action.args.empty()) continue;
      const auto other = group_of.find(action.args.front());
      if (other != group_of.end() && other->second != g) return std::nullopt;
    }
    out.push_back(std::move(*plan));
  }
  return out;
}

std::vector<std::size_t> least_interfering_order(const ground::GroundTask& task, const std::vector<SequentialPlan>& solo) {
  const EarliestScheduler scheduler(task, 1);
  std::vector<std::int64_t> alone;
  for (const SequentialPlan& plan : solo) alone.push_back(scheduler.schedule(plan).makespan);
  auto extra = [&](std::size_t a, std::size_t b) {
    SequentialPlan both = solo[a];
    both.append(solo[b]);
    return scheduler.schedule(both).makespan - std::max(alone[a], alone[b]);
  };
  std::vector<std::size_t> order{0};
  std::vector<bool> placed(solo.size(), false);
  placed[0] = true;
  while (order.size() < solo.size()) {
    std::optional<std::size_t> best;
    std::int64_t best_extra = INT64_MAX;
    for (std::size_t g = 0; g < solo.size(); ++g) {
      if (placed[g]) continue;
      const std::int64_t e = extra(order.back(), g);
      if (!best || e < best_extra) {
        best_extra = e;
        best = g;
      }
    }
    placed[*best] = true;
    order.push_back(*best);
  }
  return order;
}

std::optional<std::vector<MacroId>> group_after_group(const MacroTask& task, RelaxedHeuristic& heuristic,
                                                      const std::vector<ObjectGroup>& groups, State at,
                                                      const GreedyLimits& limits) {
  std::vector<MacroId> whole;
  ground::Conjunction required;
  std::deque<std::size_t> waiting;
  for (std::size_t g = 0; g < groups.size(); ++g) waiting.push_back(g);
  std::vector<std::size_t> failed;  // since the last group that got through
  while (!waiting.empty()) {
    const std::size_t g = waiting.front();
    waiting.pop_front();
    ground::Conjunction wanted = required;
    wanted.literals.insert(wanted.literals.end(), groups[g].goals.begin(), groups[g].goals.end());
    // A try gets a fair share of the work left, so that a group which cannot go yet (a train
    // that must let a later one pass first) leaves the rest to the groups that can.
    WorkBudget share = limits.work == nullptr ? WorkBudget{} : *limits.work;
    share.left /= waiting.size() + failed.size() + 1;
    GreedyLimits these = limits;
    if (limits.work != nullptr) these.work = &share;
    const std::uint64_t before = share.left;
    const std::optional<std::vector<MacroId>> part =
        greedy_search(task, heuristic, at, {wanted}, Guidance::kHelpfulActions, these);
    if (limits.work != nullptr) limits.work->left -= before - share.left;
    if (!part) {
      failed.push_back(g);
      continue;
    }
    for (const MacroId m : *part) task.apply(at, m);
    whole.insert(whole.end(), part->begin(), part->end());
    required = std::move(wanted);
    // Those that failed may go now: after the rest, the last to fail first (it is the likeliest
    // to have waited for the one that just got through).
    waiting.insert(waiting.end(), failed.rbegin(), failed.rend());
    failed.clear();
  }
  if (!failed.empty()) return std::nullopt;  // none of them can go
  return whole;
}

}  // namespace dartplan::solve::search
