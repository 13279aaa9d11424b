#include "dartplan/solve/lower_bound.hpp"

#include <algorithm>
#include <functional>
#include <queue>
#include <tuple>
#include <vector>

#include "dartplan/encodings/encoding.hpp"

namespace dartplan::solve {

EarliestTimes earliest_times(const ground::GroundTask& task, std::int64_t epsilon_units) {
  const std::vector<encodings::UnitDuration> durations = encodings::unit_durations(task);
  EarliestTimes out;
  std::vector<std::int64_t>& earliest = out.atoms;
  earliest.assign(task.atoms.size(), kNever);
  out.happenings.assign(task.happenings.size(), kNever);
  std::vector<bool> initial(task.atoms.size(), false);
  std::vector<bool> final_atom(task.atoms.size(), false);
  for (const ground::AtomId a : task.initial_atoms) initial[a.index()] = true;

  // Each happening waits for its positive condition atoms (an end also for its start); its time
  // is the latest time they allow.
  const std::size_t n = task.happenings.size();
  std::vector<std::uint32_t> missing(n, 0);
  std::vector<std::int64_t> ready(n, 0);
  std::vector<bool> fired(n, false);
  std::vector<std::vector<std::uint32_t>> waiting(task.atoms.size());
  auto require = [&](std::uint32_t h, const ground::Conjunction& c) {
    for (const ground::Literal& l : c.literals) {
      if (!l.positive) continue;
      waiting[l.atom.index()].push_back(h);
      ++missing[h];
    }
  };
  for (const ground::GroundAction& action : task.actions) {
    if (!durations[static_cast<std::size_t>(&action - task.actions.data())].usable) {
      missing[action.start.index()] = UINT32_MAX;  // never
      continue;
    }
    require(action.start.value, task.happening(action.start).condition);
    if (!action.durative) continue;
    require(action.end.value, task.happening(action.end).condition);
    require(action.end.value, action.invariant);
    ++missing[action.end.index()];  // its start
  }

  using Event = std::tuple<std::int64_t, int, std::uint32_t>;  // time, 0 = atom / 1 = happening, id
  std::priority_queue<Event, std::vector<Event>, std::greater<>> queue;
  for (std::uint32_t a = 0; a < task.atoms.size(); ++a) {
    if (initial[a]) queue.emplace(0, 0, a);
  }
  // A timed initial literal makes its atom true at its time (rounded down: still a bound).
  for (const ground::TimedInitialLiteral& til : task.timed_literals) {
    if (!til.literal.positive) continue;
    const auto at = (til.time * Rational(1000)).floor_int();
    queue.emplace(std::max<long long>(0, at.value_or(0)), 0, til.literal.atom.value);
  }
  for (std::uint32_t h = 0; h < n; ++h) {
    if (missing[h] == 0) queue.emplace(0, 1, h);
  }
  auto satisfy = [&](std::uint32_t h, std::int64_t at) {
    ready[h] = std::max(ready[h], at);
    if (missing[h] != UINT32_MAX && --missing[h] == 0) queue.emplace(ready[h], 1, h);
  };
  while (!queue.empty()) {
    const auto [time, kind, id] = queue.top();
    queue.pop();
    if (kind == 0) {
      if (final_atom[id]) continue;
      final_atom[id] = true;
      earliest[id] = time;
      const std::int64_t usable_at = initial[id] ? 0 : time + epsilon_units;
      for (const std::uint32_t h : waiting[id]) satisfy(h, usable_at);
      continue;
    }
    if (fired[id]) continue;
    fired[id] = true;
    out.happenings[id] = time;
    const ground::Happening& h = task.happenings[id];
    auto added = [&](const ground::EffectList& e) {
      for (const ground::AtomId a : e.adds) {
        if (!final_atom[a.index()]) queue.emplace(time, 0, a.value);
      }
    };
    added(h.effects);
    for (const ground::ConditionalEffect& c : h.conditional) added(c.effects);
    if (h.kind == ground::Happening::Kind::kStart) {
      const ground::GroundAction& action = task.action(h.action);
      satisfy(action.end.value, time + durations[h.action.index()].lower);
    }
  }

  return out;
}

std::optional<std::int64_t> makespan_lower_bound(const ground::GroundTask& task, std::int64_t epsilon_units) {
  return makespan_lower_bound(task, earliest_times(task, epsilon_units));
}

std::optional<std::int64_t> makespan_lower_bound(const ground::GroundTask& task, const EarliestTimes& times) {
  const std::vector<std::int64_t>& earliest = times.atoms;
  std::optional<std::int64_t> best;
  for (const ground::Conjunction& disjunct : task.goal) {
    std::int64_t bound = 0;
    for (const ground::Literal& l : disjunct.literals) {
      if (!l.positive) continue;
      if (earliest[l.atom.index()] == kNever) {
        bound = kNever;
        break;
      }
      bound = std::max(bound, earliest[l.atom.index()]);
    }
    if (bound != kNever && (!best || bound < *best)) best = bound;
  }
  return best;
}

}  // namespace dartplan::solve
