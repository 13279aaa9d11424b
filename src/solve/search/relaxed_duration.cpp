#include "relaxed_duration.hpp"

#include <algorithm>
#include <functional>
#include <queue>

namespace dartplan::solve::search {

using ground::AtomId;

namespace {
constexpr std::int64_t kNever = INT64_MAX / 4;
}  // namespace

RelaxedDuration::RelaxedDuration(const MacroTask& task)
    : task_(task), counts_(task), duration_(task.macros().size(), 0), time_(task.relaxed_facts(), kNever) {
  for (const MacroId m : task.macros().ids()) {
    const ground::ActionId a = task.macro(m).action;
    duration_[m] = task.task().action(a).durative ? task.duration(a).lower : 0;
  }
}

std::optional<std::int64_t> RelaxedDuration::time_to_goal(const State& s, const std::vector<ground::Conjunction>& goals) {
  const std::size_t atoms = task_.task().atoms.size();
  const IdVector<MacroId, MacroAction>& macros = task_.macros();
  for (const AtomId a : reached_) time_[a] = kNever;
  reached_.clear();
  // What holds in `s` holds at 0, before anything reached later: it never enters the queue
  // (most atoms of a large task hold or not and are needed by none of a group's macros).
  auto holds = [&](AtomId a) { return a.index() < atoms ? test(s, a) : time_[a] == 0; };
  for (const AtomId a : task_.numeric_facts_holding(s)) {
    time_[a] = 0;
    reached_.push_back(a);
  }
  counts_.lacking(s, missing_);
  ready_.assign(macros.size(), 0);
  using Item = std::pair<std::int64_t, std::size_t>;  // time, atom index
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  auto reach = [&](AtomId a, std::int64_t t) {
    if (t < time_[a] && !holds(a)) {
      if (time_[a] == kNever) reached_.push_back(a);
      time_[a] = t;
      queue.emplace(t, a.index());
    }
  };
  auto fire = [&](MacroId m) {
    const MacroAction& macro = macros[m];
    for (const AtomId a : macro.start_adds) reach(a, ready_[m]);
    for (const AtomId a : macro.end_adds) reach(a, ready_[m] + duration_[m]);
  };
  for (const MacroId m : macros.ids()) {
    if (missing_[m] == 0) fire(m);
  }
  // Once every goal atom has its final time, the rest changes no estimate.
  const std::vector<AtomId> wanted = goal_atoms_lacking(goals, holds);
  std::size_t unsettled = wanted.size();
  // Each atom enters the queue at most once per time (strictly earlier each time): the entry
  // with its final time settles it.
  while (!queue.empty() && unsettled > 0) {
    const auto [t, index] = queue.top();
    queue.pop();
    const AtomId a{index};
    if (t != time_[a]) continue;
    if (std::binary_search(wanted.begin(), wanted.end(), a)) --unsettled;
    for (const MacroId m : task_.needing(a)) {
      ready_[m] = std::max(ready_[m], t);
      if (--missing_[m] == 0) fire(m);
    }
  }
  std::optional<std::int64_t> best;
  for (const ground::Conjunction& g : goals) {
    std::int64_t latest = 0;
    for (const ground::Literal& l : g.literals) {
      if (l.positive && !holds(l.atom)) latest = std::max(latest, time_[l.atom]);
    }
    if (latest < kNever && (!best || latest < *best)) best = latest;
  }
  return best;
}

}  // namespace dartplan::solve::search
