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

namespace dartplan::solve {

std::optional<ground::GroundTask> complement_negations(const ground::GroundTask& task) {
  const std::size_t n = task.atoms.size();
  std::vector<std::uint32_t> complement(n, UINT32_MAX);
  std::vector<std::uint32_t> complemented;  // the atoms read negatively, in complement order
  auto note = [&](const ground::Conjunction& c) {
    for (const ground::Literal& l : c.literals) {
      if (l.positive || complement[l.atom.index()] != UINT32_MAX) continue;
      complement[l.atom.index()] = static_cast<std::uint32_t>(n + complemented.size());
      complemented.push_back(l.atom.value);
    }
  };
  for (const ground::Happening& h : task.happenings) {
    note(h.condition);
    for (const ground::ConditionalEffect& c : h.conditional) {
      note(c.at_start);
      note(c.over_all);
      note(c.at_end);
    }
  }
  for (const ground::GroundAction& a : task.actions) note(a.invariant);
  for (const ground::Conjunction& d : task.goal) note(d);
  if (complemented.empty()) return std::nullopt;
  ground::GroundTask out = task;
  for (const std::uint32_t a : complemented) out.atoms.push_back(task.atoms[a]);

  auto flip = [&](ground::Conjunction& c) {
    for (ground::Literal& l : c.literals) {
      if (!l.positive) l = {ground::AtomId{complement[l.atom.index()]}, true};
    }
  };
  // Deleting an atom adds its complement (unless the same effects add the atom back: adds win).
  auto mirror = [&](ground::EffectList& e) {
    std::vector<ground::AtomId> adds, deletes;
    for (const ground::AtomId a : e.deletes) {
      if (complement[a.index()] == UINT32_MAX) continue;
      if (std::find(e.adds.begin(), e.adds.end(), a) == e.adds.end()) adds.push_back(ground::AtomId{complement[a.index()]});
    }
    for (const ground::AtomId a : e.adds) {
      if (complement[a.index()] != UINT32_MAX) deletes.push_back(ground::AtomId{complement[a.index()]});
    }
    e.adds.insert(e.adds.end(), adds.begin(), adds.end());
    e.deletes.insert(e.deletes.end(), deletes.begin(), deletes.end());
  };
  for (ground::Happening& h : out.happenings) {
    flip(h.condition);
    mirror(h.effects);
    for (ground::ConditionalEffect& c : h.conditional) {
      flip(c.at_start);
      flip(c.over_all);
      flip(c.at_end);
      mirror(c.effects);
    }
  }
  for (ground::GroundAction& a : out.actions) flip(a.invariant);
  for (ground::Conjunction& d : out.goal) flip(d);
  std::vector<bool> initial(n, false);
  for (const ground::AtomId a : task.initial_atoms) initial[a.index()] = true;
  for (std::size_t a = 0; a < n; ++a) {
    if (complement[a] != UINT32_MAX && !initial[a]) out.initial_atoms.push_back(ground::AtomId{complement[a]});
  }
  for (const ground::TimedInitialLiteral& til : task.timed_literals) {
    const std::uint32_t c = complement[til.literal.atom.index()];
    if (c != UINT32_MAX) out.timed_literals.push_back({til.time, {ground::AtomId{c}, !til.literal.positive}});
  }
  return out;
}

}  // namespace dartplan::solve
