#pragma once

// The ground task as the sequential search sees it: a state is one bit per atom, and each
// ground action is a macro that runs from start to end with nothing in between.

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "dartplan/core/strong_id.hpp"
#include "dartplan/ground/ground_task.hpp"

namespace dartplan::solve::search {

using State = std::vector<std::uint64_t>;  // one bit per atom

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
  std::vector<ground::AtomId> relaxed_needs;  // positive atoms it needs from before it starts
  std::vector<ground::AtomId> relaxed_adds;
};

bool holds(const State& s, const std::vector<ground::Literal>& literals);
// Some disjunct of `goals` holds in `s`.
bool satisfies(const State& s, const std::vector<ground::Conjunction>& goals);

class MacroTask {
 public:
  // Only for tasks without conditional effects and numeric fluents (searchable()). Timed literals
  // are not macros: only the timed searches see them (timeline.hpp).
  explicit MacroTask(const ground::GroundTask& task);
  // Only the actions `keep` takes.
  MacroTask(const ground::GroundTask& task, const std::function<bool(ground::ActionId)>& keep);
  static bool searchable(const ground::GroundTask& task);

  const ground::GroundTask& task() const { return task_; }
  const IdVector<MacroId, MacroAction>& macros() const { return macros_; }
  const MacroAction& macro(MacroId m) const { return macros_[m]; }
  // The macros needing this atom before they start (relaxed_needs).
  const std::vector<MacroId>& needing(ground::AtomId atom) const { return needed_by_[atom]; }
  State initial_state() const;

  // The macros whose start conditions hold in `s`, in id order; found through one positive
  // condition atom each instead of testing every macro.
  std::vector<MacroId> applicable(const State& s) const;
  // `m` run in `s`: nullopt if its conditions after the start fail.
  std::optional<State> successor(const State& s, MacroId m) const;
  // Both halves of `m`, without checking conditions.
  void apply(State& s, MacroId m) const;

  // Does running these macros one after another from the initial state reach `goals`?
  bool reaches(const std::vector<MacroId>& plan, const std::vector<ground::Conjunction>& goals) const;
  // Drops, latest first, every macro the plan reaches the task's goal without: what is left is
  // needed, each establishing something a later one or the goal reads.
  std::vector<ground::ActionId> without_useless_actions(std::vector<MacroId> plan) const;
  std::vector<ground::ActionId> actions(const std::vector<MacroId>& plan) const;

 private:
  const ground::GroundTask& task_;
  IdVector<MacroId, MacroAction> macros_;
  IdVector<ground::AtomId, std::vector<MacroId>> needed_by_;
  IdVector<ground::AtomId, std::vector<MacroId>> keyed_by_;  // by one positive start condition
  std::vector<MacroId> unkeyed_;                             // no positive start condition
};

}  // namespace dartplan::solve::search
