#pragma once

// Temporal h-max over the macro task: the earliest time each atom can hold when deletes are
// ignored and every macro runs as soon as what it needs holds (its start's adds at once, its
// end's a duration later); the goal's estimate is its latest atom (the cheapest disjunct). An
// estimate of the time still needed, for searches that weigh time.

#include <cstdint>
#include <optional>
#include <vector>

#include "macro_task.hpp"
#include "need_counts.hpp"

namespace dartplan::solve::search {

class RelaxedDuration {
 public:
  explicit RelaxedDuration(const MacroTask& task);
  // nullopt if the relaxation cannot reach `goals` from `s`.
  std::optional<std::int64_t> time_to_goal(const State& s, const std::vector<ground::Conjunction>& goals);

 private:
  const MacroTask& task_;
  NeedCounts counts_;
  IdVector<MacroId, std::int64_t> duration_;
  // Of the atoms not holding in the state (which hold at 0), except the numeric facts holding
  // there; reset along `reached_`.
  IdVector<ground::AtomId, std::int64_t> time_;
  std::vector<ground::AtomId> reached_;
  IdVector<MacroId, std::uint32_t> missing_;
  IdVector<MacroId, std::int64_t> ready_;
};

}  // namespace dartplan::solve::search
