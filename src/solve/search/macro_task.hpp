#pragma once

// The ground task as the sequential search sees it: a state is one bit per atom (and, where
// fluents matter, one more word naming their values), and each ground action is a macro that
// runs from start to end with nothing in between.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "dartplan/core/strong_id.hpp"
#include "dartplan/ground/fluent_values.hpp"
#include "dartplan/ground/ground_task.hpp"
#include "dartplan/ground/unit_durations.hpp"
#include "dartplan/solve/sequential_search.hpp"

namespace dartplan::solve::search {

// One bit per atom; with tracked fluents, a last word: the index of their values (MacroTask).
using State = std::vector<std::uint64_t>;

inline bool test(const State& s, ground::AtomId atom) { return ((s[atom.index() / 64] >> (atom.index() % 64)) & 1U) != 0; }
inline void set(State& s, ground::AtomId atom, bool value) {
  const std::uint64_t bit = std::uint64_t{1} << (atom.index() % 64);
  std::uint64_t& word = s[atom.index() / 64];
  word = value ? (word | bit) : (word & ~bit);
}

struct StateHash {
  std::size_t operator()(const State& s) const {
    std::uint64_t h = 1469598103934665603ULL;
    for (const std::uint64_t w : s) h = (h ^ w) * 1099511628211ULL;
    return static_cast<std::size_t>(h);
  }
};

using MacroId = StrongId<struct MacroTag>;

// One action run from start to end with nothing in between.
struct MacroAction {
  ground::ActionId action;
  std::vector<ground::Literal> before;  // read before the start
  std::vector<ground::Literal> during;  // read after the start's effects (invariant and end condition)
  std::vector<ground::AtomId> start_adds, start_deletes, end_adds, end_deletes;
  // Positive atoms it needs from before it starts, and its numeric start conditions as facts of
  // the relaxation (relaxed_facts()); what it adds, with the numeric facts its updates may make
  // true.
  std::vector<ground::AtomId> relaxed_needs;
  std::vector<ground::AtomId> relaxed_adds;
  // On the tracked fluents: comparisons read before the start and after it, each half's updates.
  std::vector<ground::NumericCondition> numeric_before, numeric_during;
  std::vector<ground::NumericEffect> start_updates, end_updates;
  // An envelope: `inner` runs within this action, an ε after its start, on what its start gives
  // and its end takes away (mending while a match burns). Its conditions before its start and
  // after it include the outer action's invariant.
  std::optional<ground::ActionId> inner;
  std::vector<ground::Literal> inner_before, inner_during;
  std::vector<ground::AtomId> inner_start_adds, inner_start_deletes, inner_end_adds, inner_end_deletes;
  bool state_duration = false;  // read from the tracked fluents where it starts
  bool numeric() const {
    return state_duration || !numeric_before.empty() || !numeric_during.empty() || !start_updates.empty() ||
           !end_updates.empty();
  }
};

bool holds(const State& s, const std::vector<ground::Literal>& literals);

// What every macro task of one ground task shares, computed once for many: the unit durations
// (exact arithmetic over every action) and the tracked fluents. One task per goal group paid for
// them again and again (with the filter over every action, a sixth of the weave on the paper
// suite's 101 k actions).
struct MacroTaskBasis {
  explicit MacroTaskBasis(const ground::GroundTask& task);
  IdVector<ground::ActionId, ground::UnitDuration> durations;
  std::vector<ground::FluentId> tracked;
  State initially_true;  // the initial state's atoms, as state bits
};

class MacroTask {
 public:
  // Only for tasks without conditional effects (searchable()). Timed literals are not macros:
  // only the timed searches see them (timeline.hpp). Fluents are tracked where a condition or a
  // duration reads them, or an update of a tracked one does (not total-fuel-used, which only the
  // metric reads), and where they start undefined (an update of one would fail).
  explicit MacroTask(const ground::GroundTask& task);
  // Only the actions `keep` takes.
  MacroTask(const ground::GroundTask& task, const std::function<bool(ground::ActionId)>& keep);
  // Only the actions listed (in id order), over a shared basis.
  MacroTask(const ground::GroundTask& task, std::shared_ptr<const MacroTaskBasis> basis,
            const std::vector<ground::ActionId>& actions);
  // With envelopes (MacroAction::inner) for the sequential search: where an atom only holds while
  // the action whose start adds it runs (never initially, every adder a start whose end deletes
  // it), each action needing it runs inside each such adder that outlasts it by two ε. Capped
  // at four envelopes an action. Such atoms are then given by no macro in the relaxation (they
  // never hold between whole actions), except inside envelopes.
  static MacroTask with_envelopes(const ground::GroundTask& task, std::int64_t epsilon_units);
  static bool searchable(const ground::GroundTask& task);
  // Whether the task has fluents the search tracks (the timed searches take none).
  bool tracks_fluents() const { return !basis_->tracked.empty(); }
  // The words of a state that hold atoms (the rest name fluent values).
  std::size_t atom_words() const { return atom_words_; }

  const ground::GroundTask& task() const { return task_; }
  const ground::UnitDuration& duration(ground::ActionId a) const { return basis_->durations[a]; }
  const IdVector<MacroId, MacroAction>& macros() const { return macros_; }
  const MacroAction& macro(MacroId m) const { return macros_[m]; }
  // The macros needing this atom or numeric fact before they start (relaxed_needs).
  const std::vector<MacroId>& needing(ground::AtomId atom) const { return needed_by_[atom]; }
  // The relaxation's facts: the task's atoms, then one per numeric start condition of a macro
  // (AtomId{atoms + k}), true in a state where it holds and added by every macro whose updates
  // may move it towards holding (a recharge for `(>= (energy r) 8)`, not a move).
  std::size_t relaxed_facts() const { return task_.atoms.size() + numeric_facts_.size(); }
  // The numeric facts that hold in `s`.
  const std::vector<ground::AtomId>& numeric_facts_holding(const State& s) const;
  State initial_state() const;

  // The macros whose start conditions hold in `s`, in id order; found through one positive
  // condition atom each instead of testing every macro.
  std::vector<MacroId> applicable(const State& s) const;
  // `m` run in `s`: nullopt if its numeric start conditions, its duration or its conditions
  // after the start fail.
  std::optional<State> successor(const State& s, MacroId m) const;
  // Both halves of `m`, without checking conditions.
  void apply(State& s, MacroId m) const;
  // Some disjunct of `goals` holds in `s`.
  bool satisfies(const State& s, const std::vector<ground::Conjunction>& goals) const;

  // Does running these macros one after another from the initial state reach `goals`?
  bool reaches(const std::vector<MacroId>& plan, const std::vector<ground::Conjunction>& goals) const;
  // Drops, latest first, every macro the plan reaches the task's goal without: what is left is
  // needed, each establishing something a later one or the goal reads.
  SequentialPlan without_useless_actions(std::vector<MacroId> plan) const;
  SequentialPlan actions(const std::vector<MacroId>& plan) const;

 private:
  void add_envelopes(std::int64_t epsilon_units);
  void index_macros();
  std::optional<State> step(const State& s, MacroId m, bool check) const;
  const ground::FluentValues& values(const State& s) const { return valuations_[s.back()]; }
  std::uint64_t intern(ground::FluentValues values) const;

  const ground::GroundTask& task_;
  std::shared_ptr<const MacroTaskBasis> basis_;
  std::size_t atom_words_ = 0;
  // Every valuation of the tracked fluents a state has named, and its index: states stay words
  // to hash and compare. Growing them does not change what a state means.
  struct TrackedHash {
    std::size_t operator()(const ground::FluentValues& values) const;
  };
  mutable std::vector<ground::FluentValues> valuations_;
  // By valuation: the numeric facts that hold in it, once asked for (the heuristic asks for
  // every state, and many states share their values).
  mutable std::vector<std::optional<std::vector<ground::AtomId>>> facts_holding_;
  mutable std::unordered_map<ground::FluentValues, std::uint64_t, TrackedHash> valuation_index_;  // tracked ones only
  IdVector<MacroId, MacroAction> macros_;
  std::vector<ground::NumericCondition> numeric_facts_;
  IdVector<ground::AtomId, std::vector<MacroId>> needed_by_;
  // By one positive start condition, the one least likely to hold (applicable() tests the
  // macros keyed by the atoms that do).
  IdVector<ground::AtomId, std::vector<MacroId>> keyed_by_;
  std::vector<MacroId> unkeyed_;                             // no positive start condition
  State keys_;  // the atoms keying some macro, as state bits (most true atoms key none)
};

}  // namespace dartplan::solve::search
