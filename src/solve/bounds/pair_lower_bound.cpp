#include <algorithm>
#include <numeric>
#include <vector>

#include "dartplan/ground/unit_durations.hpp"
#include "dartplan/solve/lower_bound.hpp"

namespace dartplan::solve {

namespace {

// Temporal h² over happenings, computed by rounds until nothing changes. T(p, q) is a lower bound
// on the earliest time of a state holding both p and q, for the states of any plan serialised
// at its happenings' times (simultaneous happenings do not interfere, so any order of them is a
// serialisation); T(p, p) is p's own time.
class PairTimes {
 public:
  PairTimes(const ground::GroundTask& task, std::int64_t epsilon) : task_(task), epsilon_(epsilon), n_(task.atoms.size()) {
    times_.assign(n_ * n_, kNever);
    initial_.assign(n_, false);
    for (const ground::AtomId a : task.initial_atoms) initial_[a.index()] = true;
    for (const ground::AtomId a : task.initial_atoms) {
      for (const ground::AtomId b : task.initial_atoms) at(a.index(), b.index()) = 0;
    }
    const IdVector<ground::ActionId, ground::UnitDuration> durations = ground::unit_durations(task);
    for (const ground::Happening& h : task.happenings) {
      Reads reads;
      for (const ground::Literal& l : h.condition.literals) {
        if (l.positive) reads.atoms.push_back(l.atom.index());
      }
      const ground::GroundAction& action = task.action(h.action);
      const ground::UnitDuration& duration = durations[h.action];
      reads.usable = duration.usable;
      if (h.kind == ground::Happening::Kind::kEnd) {
        // Over-all conditions hold in the state just before the end, as its own conditions do.
        for (const ground::Literal& l : action.invariant.literals) {
          if (l.positive) reads.atoms.push_back(l.atom.index());
        }
        reads.start = action.start.index();
        reads.min_duration = duration.lower;
      }
      std::sort(reads.atoms.begin(), reads.atoms.end());
      reads.atoms.erase(std::unique(reads.atoms.begin(), reads.atoms.end()), reads.atoms.end());
      // Conditional effects count as unconditional adds and never delete: optimistic, so admissible.
      for (const ground::AtomId a : h.effects.adds) reads.adds.push_back(a.index());
      for (const ground::ConditionalEffect& c : h.conditional) {
        for (const ground::AtomId a : c.effects.adds) reads.adds.push_back(a.index());
      }
      std::sort(reads.adds.begin(), reads.adds.end());
      reads.adds.erase(std::unique(reads.adds.begin(), reads.adds.end()), reads.adds.end());
      for (const ground::AtomId a : h.effects.deletes) reads.deletes.push_back(a.index());
      std::sort(reads.deletes.begin(), reads.deletes.end());
      reads_.push_back(std::move(reads));
    }
    happening_times_.assign(task.happenings.size(), kNever);  // by happening index
  }

  // False if the work exceeded `budget` (inner steps) before the times settled.
  bool settle(std::uint64_t budget) {
    std::vector<bool> atom_changed(n_, true);
    std::vector<bool> happening_changed(task_.happenings.size(), true);
    std::uint64_t work = 0;
    for (bool changed = true; changed;) {
      changed = false;
      std::vector<bool> next_atom_changed(n_, false);
      std::vector<bool> next_happening_changed(task_.happenings.size(), false);
      for (std::size_t h = 0; h < reads_.size(); ++h) {
        const Reads& r = reads_[h];
        if (!r.usable) continue;
        // Without conditions its carried pairs follow the singletons, which change anywhere.
        const bool dirty = r.atoms.empty() || std::any_of(r.atoms.begin(), r.atoms.end(), [&](std::size_t a) { return atom_changed[a]; }) ||
                           (r.start != SIZE_MAX && happening_changed[r.start]);
        if (!dirty) continue;
        const std::int64_t t = happening_time(r);
        work += r.atoms.size() * r.atoms.size();
        if (t == kNever) continue;
        if (t < happening_times_[h]) {
          happening_times_[h] = t;
          next_happening_changed[h] = true;
          changed = true;
        }
        for (const std::size_t p : r.adds) {
          for (std::size_t q = 0; q < n_; ++q) {
            const std::int64_t candidate = carried_time(r, t, q);
            if (candidate < at(p, q)) {
              at(p, q) = candidate;
              at(q, p) = candidate;
              next_atom_changed[p] = true;
              next_atom_changed[q] = true;
              changed = true;
            }
          }
          work += n_ * (r.atoms.size() + 1);
        }
        if (work > budget) return false;
      }
      atom_changed = std::move(next_atom_changed);
      happening_changed = std::move(next_happening_changed);
    }
    return true;
  }

  std::int64_t together(std::size_t p, std::size_t q) const { return times_[p * n_ + q]; }
  IdVector<ground::HappeningId, std::int64_t> happening_times() const {
    IdVector<ground::HappeningId, std::int64_t> out(happening_times_.size(), kNever);
    for (const ground::HappeningId h : out.ids()) out[h] = happening_times_[h.index()];
    return out;
  }

 private:
  struct Reads {
    std::vector<std::size_t> atoms;  // positive conditions (an end's: also its over-all ones)
    std::vector<std::size_t> adds;
    std::vector<std::size_t> deletes;  // sorted
    std::size_t start = SIZE_MAX;  // an end's start happening
    std::int64_t min_duration = 0;
    bool usable = true;
  };

  std::int64_t& at(std::size_t p, std::size_t q) { return times_[p * n_ + q]; }
  std::int64_t at(std::size_t p, std::size_t q) const { return times_[p * n_ + q]; }

  // A happening reads its conditions an ε after the state that first holds each pair of them
  // (that state was made by a happening writing one of them), unless both held initially.
  std::int64_t happening_time(const Reads& r) const {
    std::int64_t t = 0;
    if (r.start != SIZE_MAX) {
      if (happening_times_[r.start] == kNever) return kNever;
      t = happening_times_[r.start] + r.min_duration;
    }
    for (std::size_t i = 0; i < r.atoms.size(); ++i) {
      for (std::size_t j = i; j < r.atoms.size(); ++j) {
        const std::size_t a = r.atoms[i], b = r.atoms[j];
        const std::int64_t pair = at(a, b);
        if (pair == kNever) return kNever;
        t = std::max(t, initial_[a] && initial_[b] && pair == 0 ? 0 : pair + epsilon_);
      }
    }
    return t;
  }

  // The earliest time p (added by the happening at t) and q hold together after it: q is added
  // with p, or it held just before the happening together with every condition of it.
  std::int64_t carried_time(const Reads& r, std::int64_t t, std::size_t q) const {
    if (std::binary_search(r.adds.begin(), r.adds.end(), q)) return t;
    if (std::binary_search(r.deletes.begin(), r.deletes.end(), q)) return kNever;
    std::int64_t time = std::max(t, at(q, q));
    for (const std::size_t a : r.atoms) time = std::max(time, at(a, q));
    return time;
  }

  const ground::GroundTask& task_;
  std::int64_t epsilon_;
  std::size_t n_;
  std::vector<std::int64_t> times_;
  std::vector<bool> initial_;
  std::vector<Reads> reads_;
  std::vector<std::int64_t> happening_times_;
};

}  // namespace

std::optional<PairBound> pair_lower_bound(const ground::GroundTask& task, std::int64_t epsilon_units, std::uint64_t budget) {
  if (!task.timed_literals.empty()) return std::nullopt;  // a timed literal's state is not a happening's
  const std::size_t n = task.atoms.size();
  if (n * n > budget) return std::nullopt;
  PairTimes times(task, epsilon_units);
  if (!times.settle(budget)) return std::nullopt;

  PairBound out;
  out.happenings = times.happening_times();
  for (const ground::Conjunction& disjunct : task.goal) {
    std::int64_t bound = 0;
    std::optional<std::pair<ground::AtomId, ground::AtomId>> apart;
    for (const ground::Literal& a : disjunct.literals) {
      for (const ground::Literal& b : disjunct.literals) {
        if (!a.positive || !b.positive || bound == kNever) continue;
        const std::int64_t pair = times.together(a.atom.index(), b.atom.index());
        if (pair == kNever) apart = std::pair(a.atom, b.atom);
        bound = std::max(bound, pair);
      }
    }
    if (bound == kNever) {
      if (!out.never_together) out.never_together = apart;
      continue;
    }
    if (!out.makespan || bound < *out.makespan) out.makespan = bound;
  }
  if (out.makespan) out.never_together.reset();
  return out;
}

}  // namespace dartplan::solve
