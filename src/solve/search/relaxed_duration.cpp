#include "relaxed_duration.hpp"

#include <functional>
#include <queue>

#include "dartplan/ground/unit_durations.hpp"

namespace dartplan::solve::search {

using ground::AtomId;

namespace {
constexpr std::int64_t kNever = INT64_MAX / 4;
}  // namespace

RelaxedDuration::RelaxedDuration(const MacroTask& task) : task_(task), duration_(task.macros().size(), 0) {
  const IdVector<ground::ActionId, ground::UnitDuration> durations = ground::unit_durations(task.task());
  for (const MacroId m : task.macros().ids()) {
    const ground::ActionId a = task.macro(m).action;
    duration_[m] = task.task().action(a).durative ? durations[a].lower : 0;
  }
}

std::optional<std::int64_t> RelaxedDuration::time_to_goal(const State& s, const std::vector<ground::Conjunction>& goals) {
  const ground::GroundTask& task = task_.task();
  const IdVector<MacroId, MacroAction>& macros = task_.macros();
  time_.assign(task_.relaxed_facts(), kNever);
  missing_.resize(macros.size());
  ready_.assign(macros.size(), 0);
  using Item = std::pair<std::int64_t, std::size_t>;  // time, atom index
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  auto reach = [&](AtomId a, std::int64_t t) {
    if (t < time_[a]) {
      time_[a] = t;
      queue.emplace(t, a.index());
    }
  };
  auto fire = [&](MacroId m) {
    const MacroAction& macro = macros[m];
    for (const AtomId a : macro.start_adds) reach(a, ready_[m]);
    for (const AtomId a : macro.end_adds) reach(a, ready_[m] + duration_[m]);
  };
  for (const AtomId a : task.atoms.ids()) {
    if (test(s, a)) reach(a, 0);
  }
  for (const AtomId a : task_.numeric_facts_holding(s)) reach(a, 0);
  for (const MacroId m : macros.ids()) {
    missing_[m] = static_cast<std::uint32_t>(macros[m].relaxed_needs.size());
    if (missing_[m] == 0) fire(m);
  }
  IdVector<AtomId, bool> done(task_.relaxed_facts(), false);
  while (!queue.empty()) {
    const auto [t, index] = queue.top();
    queue.pop();
    const AtomId a{index};
    if (done[a] || t != time_[a]) continue;
    done[a] = true;
    for (const MacroId m : task_.needing(a)) {
      ready_[m] = std::max(ready_[m], t);
      if (--missing_[m] == 0) fire(m);
    }
  }
  std::optional<std::int64_t> best;
  for (const ground::Conjunction& g : goals) {
    std::int64_t latest = 0;
    for (const ground::Literal& l : g.literals) {
      if (l.positive) latest = std::max(latest, time_[l.atom]);
    }
    if (latest < kNever && (!best || latest < *best)) best = latest;
  }
  return best;
}

}  // namespace dartplan::solve::search
