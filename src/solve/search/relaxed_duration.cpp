#include "relaxed_duration.hpp"

#include <functional>
#include <queue>

namespace dartplan::solve::search {

using ground::AtomId;

namespace {
constexpr std::int64_t kNever = INT64_MAX / 4;
}  // namespace

RelaxedDuration::RelaxedDuration(const MacroTask& task) : task_(task), duration_(task.macros().size(), 0) {
  for (const MacroId m : task.macros().ids()) {
    const ground::ActionId a = task.macro(m).action;
    duration_[m] = task.task().action(a).durative ? task.duration(a).lower : 0;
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
  for (const MacroId m : macros.ids()) missing_[m] = static_cast<std::uint32_t>(macros[m].relaxed_needs.size());
  done_.assign(task_.relaxed_facts(), false);
  // What holds in `s` holds at 0, before anything reached later: settled without the queue
  // (most atoms of a large task hold or not and are needed by none of a group's macros).
  std::vector<MacroId> enabled;
  auto settle = [&](AtomId a) {
    time_[a] = 0;
    done_[a] = true;
    for (const MacroId m : task_.needing(a)) {
      if (--missing_[m] == 0) enabled.push_back(m);
    }
  };
  for (std::size_t word = 0; word < task_.atom_words(); ++word) {
    for (std::uint64_t bits = s[word]; bits != 0; bits &= bits - 1) {
      const AtomId a{word * 64 + static_cast<std::size_t>(__builtin_ctzll(bits))};
      if (a.index() >= task.atoms.size()) break;
      settle(a);
    }
  }
  for (const AtomId a : task_.numeric_facts_holding(s)) settle(a);
  for (const MacroId m : macros.ids()) {
    if (macros[m].relaxed_needs.empty()) fire(m);
  }
  for (const MacroId m : enabled) fire(m);
  while (!queue.empty()) {
    const auto [t, index] = queue.top();
    queue.pop();
    const AtomId a{index};
    if (done_[a] || t != time_[a]) continue;
    done_[a] = true;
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
