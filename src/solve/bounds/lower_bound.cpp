#include "dartplan/solve/lower_bound.hpp"

#include <algorithm>
#include <functional>
#include <queue>
#include <tuple>
#include <vector>

#include "dartplan/core/time_units.hpp"
#include "dartplan/ground/unit_durations.hpp"

namespace dartplan::solve {

namespace {

using ground::AtomId;
using ground::HappeningId;

// Temporal h-max as a Dijkstra-like sweep over atoms and happenings in time order. Each
// happening waits for its positive condition atoms (an end also for its start); its time is the
// latest time they allow. A happening that can never happen misses one forever.
class EarliestSweep {
 public:
  EarliestSweep(const ground::GroundTask& task, std::int64_t epsilon_units)
      : task_(task), epsilon_(epsilon_units), durations_(ground::unit_durations(task)),
        initial_(task.atoms.size(), false), settled_(task.atoms.size(), false),
        missing_(task.happenings.size(), 0), ready_(task.happenings.size(), 0), fired_(task.happenings.size(), false),
        waiting_(task.atoms.size()) {
    out_.atoms.assign(task.atoms.size(), kNever);
    out_.happenings.assign(task.happenings.size(), kNever);
    for (const AtomId a : task.initial_atoms) initial_[a] = true;
    for (const ground::ActionId a : task.actions.ids()) {
      const ground::GroundAction& action = task.action(a);
      if (!durations_[a].usable) {
        missing_[action.start] = kForever;
        continue;
      }
      require(action.start, task.happening(action.start).condition);
      if (!action.durative) continue;
      require(action.end, task.happening(action.end).condition);
      require(action.end, action.invariant);
      ++missing_[action.end];  // its start
    }
  }

  EarliestTimes run() {
    for (const AtomId a : task_.atoms.ids()) {
      if (initial_[a]) queue_.emplace(0, kAtom, a.index());
    }
    // A timed initial literal makes its atom true at its time (rounded down: still a bound).
    for (const ground::TimedInitialLiteral& til : task_.timed_literals) {
      if (!til.literal.positive) continue;
      const std::int64_t at = to_units(til.time, Rounding::kDown).value_or(0);
      queue_.emplace(std::max<std::int64_t>(0, at), kAtom, til.literal.atom.index());
    }
    for (const HappeningId h : task_.happenings.ids()) {
      if (missing_[h] == 0) queue_.emplace(0, kHappening, h.index());
    }
    while (!queue_.empty()) {
      const auto [time, kind, index] = queue_.top();
      queue_.pop();
      if (kind == kAtom) {
        settle(AtomId{index}, time);
      } else {
        fire(HappeningId{index}, time);
      }
    }
    return std::move(out_);
  }

 private:
  static constexpr std::uint32_t kForever = UINT32_MAX;
  static constexpr int kAtom = 0;  // atoms settle before happenings at the same time
  static constexpr int kHappening = 1;

  void require(HappeningId h, const ground::Conjunction& c) {
    for (const ground::Literal& l : c.literals) {
      if (!l.positive) continue;
      waiting_[l.atom].push_back(h);
      ++missing_[h];
    }
  }
  void satisfy(HappeningId h, std::int64_t at) {
    ready_[h] = std::max(ready_[h], at);
    if (missing_[h] != kForever && --missing_[h] == 0) queue_.emplace(ready_[h], kHappening, h.index());
  }
  void settle(AtomId a, std::int64_t time) {
    if (settled_[a]) return;
    settled_[a] = true;
    out_.atoms[a] = time;
    const std::int64_t usable_at = initial_[a] ? 0 : time + epsilon_;
    for (const HappeningId h : waiting_[a]) satisfy(h, usable_at);
  }
  void fire(HappeningId id, std::int64_t time) {
    if (fired_[id]) return;
    fired_[id] = true;
    out_.happenings[id] = time;
    const ground::Happening& h = task_.happening(id);
    auto added = [&](const ground::EffectList& e) {
      for (const AtomId a : e.adds) {
        if (!settled_[a]) queue_.emplace(time, kAtom, a.index());
      }
    };
    added(h.effects);
    for (const ground::ConditionalEffect& c : h.conditional) added(c.effects);
    if (h.kind == ground::Happening::Kind::kStart) satisfy(task_.action(h.action).end, time + durations_[h.action].lower);
  }

  const ground::GroundTask& task_;
  std::int64_t epsilon_;
  IdVector<ground::ActionId, ground::UnitDuration> durations_;
  IdVector<AtomId, bool> initial_;
  IdVector<AtomId, bool> settled_;
  IdVector<HappeningId, std::uint32_t> missing_;
  IdVector<HappeningId, std::int64_t> ready_;
  IdVector<HappeningId, bool> fired_;
  IdVector<AtomId, std::vector<HappeningId>> waiting_;
  using Event = std::tuple<std::int64_t, int, std::size_t>;  // time, kind, index
  std::priority_queue<Event, std::vector<Event>, std::greater<>> queue_;
  EarliestTimes out_;
};

}  // namespace

EarliestTimes earliest_times(const ground::GroundTask& task, std::int64_t epsilon_units) {
  return EarliestSweep(task, epsilon_units).run();
}

std::optional<std::int64_t> makespan_lower_bound(const ground::GroundTask& task, std::int64_t epsilon_units) {
  return makespan_lower_bound(task, earliest_times(task, epsilon_units));
}

std::optional<std::int64_t> makespan_lower_bound(const ground::GroundTask& task, const EarliestTimes& times) {
  const IdVector<ground::AtomId, std::int64_t>& earliest = times.atoms;
  IdVector<ground::AtomId, bool> timed(task.atoms.size(), false);
  for (const ground::TimedInitialLiteral& til : task.timed_literals) {
    if (til.literal.positive) timed[til.literal.atom] = true;
  }
  std::optional<std::int64_t> best;
  for (const ground::Conjunction& disjunct : task.goal) {
    std::int64_t bound = 0;
    for (const ground::Literal& l : disjunct.literals) {
      if (!l.positive || timed[l.atom]) continue;
      if (earliest[l.atom] == kNever) {
        bound = kNever;
        break;
      }
      bound = std::max(bound, earliest[l.atom]);
    }
    if (bound != kNever && (!best || bound < *best)) best = bound;
  }
  return best;
}

}  // namespace dartplan::solve

namespace dartplan::solve {

std::optional<ground::GroundTask> complement_negations(const ground::GroundTask& task) {
  using ground::AtomId;
  // By atom read negatively: its complement atom (numbered after the task's own).
  IdVector<AtomId, std::optional<AtomId>> complement(task.atoms.size());
  std::vector<AtomId> complemented;  // the atoms read negatively, in complement order
  ground::for_each_condition(task, [&](const ground::Conjunction& c) {
    for (const ground::Literal& l : c.literals) {
      if (l.positive || complement[l.atom]) continue;
      complement[l.atom] = AtomId{task.atoms.size() + complemented.size()};
      complemented.push_back(l.atom);
    }
  });
  if (complemented.empty()) return std::nullopt;
  ground::GroundTask out = task;
  for (const AtomId a : complemented) out.atoms.push_back(task.atom(a));

  auto flip = [&](ground::Conjunction& c) {
    for (ground::Literal& l : c.literals) {
      if (!l.positive) l = {*complement[l.atom], true};
    }
  };
  // Deleting an atom adds its complement (unless the same effects add the atom back: adds win).
  auto mirror = [&](ground::EffectList& e) {
    std::vector<AtomId> adds, deletes;
    for (const AtomId a : e.deletes) {
      if (!complement[a]) continue;
      if (std::find(e.adds.begin(), e.adds.end(), a) == e.adds.end()) adds.push_back(*complement[a]);
    }
    for (const AtomId a : e.adds) {
      if (complement[a]) deletes.push_back(*complement[a]);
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
  IdVector<AtomId, bool> initial(task.atoms.size(), false);
  for (const AtomId a : task.initial_atoms) initial[a] = true;
  for (const AtomId a : task.atoms.ids()) {
    if (complement[a] && !initial[a]) out.initial_atoms.push_back(*complement[a]);
  }
  for (const ground::TimedInitialLiteral& til : task.timed_literals) {
    if (const std::optional<AtomId> c = complement[til.literal.atom]) out.timed_literals.push_back({til.time, {*c, !til.literal.positive}});
  }
  return out;
}

}  // namespace dartplan::solve
