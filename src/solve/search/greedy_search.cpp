#include "greedy_search.hpp"

#include <algorithm>
#include <functional>
#include <iterator>
#include <queue>
#include <tuple>
#include <unordered_map>

namespace dartplan::solve::search {

namespace {

struct Node {
  std::optional<std::size_t> parent;
  MacroId macro;
  std::size_t depth = 0;
};

std::vector<MacroId> path_to(const std::vector<Node>& nodes, std::size_t n) {
  std::vector<MacroId> out;
  for (; nodes[n].parent; n = *nodes[n].parent) out.push_back(nodes[n].macro);
  std::reverse(out.begin(), out.end());
  return out;
}

bool out_of_limits(const GreedyLimits& limits) {
  if (limits.interrupted != nullptr && limits.interrupted->load()) return true;
  if (std::chrono::steady_clock::now() <= limits.deadline) return false;
  if (limits.cut_short != nullptr) *limits.cut_short = true;
  return true;
}

}  // namespace

std::optional<std::vector<MacroId>> greedy_search(const MacroTask& task, RelaxedHeuristic& heuristic, const State& initial,
                                                  const std::vector<ground::Conjunction>& goals, Guidance guidance,
                                                  const GreedyLimits& limits) {
  const bool ff_guided = guidance != Guidance::kAdditive;  // FF's heuristic and its helpful actions
  const bool keep_the_others = guidance == Guidance::kHelpfulActions;
  std::vector<State> states{initial};
  std::vector<Node> nodes{{std::nullopt, MacroId{}, 0}};
  std::unordered_map<State, std::size_t, StateHash> seen{{initial, 0}};
  using Entry = std::tuple<std::uint64_t, std::size_t, std::size_t>;  // h, depth, node
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const auto h0 = heuristic.h_add(initial, goals);
  if (!h0) return std::nullopt;
  open.emplace(*h0, 0, 0);
  IdVector<MacroId, bool> helpful;
  // The successors helpful actions passed over, for when those run out (the search stays
  // complete: a train may have to step aside, which no relaxed plan asks for).
  std::vector<std::pair<std::size_t, MacroId>> passed_over;
  auto add = [&](std::size_t n, MacroId m) {
    std::optional<State> next = task.successor(states[n], m);
    if (!next || seen.count(*next) != 0U) return true;
    const std::optional<std::uint64_t> hn =
        ff_guided ? heuristic.relaxed_plan(*next, goals, nullptr) : heuristic.h_add(*next, goals);
    if (!hn) return true;
    if (states.size() >= limits.max_states || (limits.work != nullptr && !limits.work->spend())) return false;
    if ((states.size() & 63U) == 0 && out_of_limits(limits)) return false;
    const std::size_t id = states.size();
    seen.emplace(*next, id);
    states.push_back(std::move(*next));
    nodes.push_back({n, m, nodes[n].depth + 1});
    open.emplace(*hn, nodes[n].depth + 1, id);
    return true;
  };
  while (!open.empty() || !passed_over.empty()) {
    if (open.empty()) {
      for (const auto& [n, m] : passed_over) {
        if (!add(n, m)) return std::nullopt;
      }
      passed_over.clear();
      continue;
    }
    const std::size_t n = std::get<2>(open.top());
    open.pop();
    if (task.satisfies(states[n], goals)) return path_to(nodes, n);
    // Every expansion: on large tasks (64 trains) one costs a tenth of a second.
    if (out_of_limits(limits)) return std::nullopt;
    std::vector<MacroId> successors = task.applicable(states[n]);
    if (ff_guided) {
      if (!heuristic.relaxed_plan(states[n], goals, &helpful)) helpful.assign(task.macros().size(), false);
      std::vector<MacroId> preferred;
      for (const MacroId m : successors) {
        if (helpful[m]) {
          preferred.push_back(m);
        } else if (keep_the_others) {
          passed_over.emplace_back(n, m);
        }
      }
      if (!preferred.empty()) {
        successors = std::move(preferred);
      } else if (keep_the_others) {
        passed_over.resize(passed_over.size() - successors.size());
      }
    }
    for (const MacroId m : successors) {
      if (!add(n, m)) return std::nullopt;
    }
  }
  return std::nullopt;
}

}  // namespace dartplan::solve::search
