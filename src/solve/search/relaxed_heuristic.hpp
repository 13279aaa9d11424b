#pragma once

// Delete-relaxation estimates over the macro task, with unit costs: h_add (the sum of the
// relaxed costs of the goal's positive atoms, for its cheapest disjunct) and FF's relaxed plan
// read off h_add's best supporters (its size, and which macros are in it: the helpful ones are
// those of them that apply). Each call computes its own estimate from scratch.

#include <cstdint>
#include <functional>
#include <optional>
#include <queue>
#include <utility>
#include <vector>

#include "macro_task.hpp"
#include "need_counts.hpp"

namespace dartplan::solve::search {

class RelaxedHeuristic {
 public:
  explicit RelaxedHeuristic(const MacroTask& task) : task_(task), counts_(task) {}

  // nullopt if the relaxation cannot reach `goals` from `s`.
  std::optional<std::uint64_t> h_add(const State& s, const std::vector<ground::Conjunction>& goals);
  // Which macros relaxed_plan marks: all of the plan's, or FF's helpful actions (those of the
  // plan's that add what it wants at its first layer: a goal atom, or a need of a plan macro
  // one step from applicable).
  enum class Marks { kWholePlan, kFirstLayer };
  // The relaxed plan's size (FF's heuristic); `marked`, if given, marks its macros as asked.
  std::optional<std::uint64_t> relaxed_plan(const State& s, const std::vector<ground::Conjunction>& goals,
                                            IdVector<MacroId, bool>* marked, Marks marks = Marks::kWholePlan);

 private:
  static constexpr std::uint64_t kInfinite = UINT64_MAX / 4;
  // Fills cost_ and supporter_ for `s`; returns the cheapest goal disjunct and its h_add.
  std::optional<std::pair<const ground::Conjunction*, std::uint64_t>> evaluate(
      const State& s, const std::vector<ground::Conjunction>& goals);
  // The atom's cost in the state last evaluated: 0 where it holds there.
  std::uint64_t cost(ground::AtomId a) const { return holds(a) ? 0 : cost_[a]; }
  bool holds(ground::AtomId a) const { return a.index() < atoms_ ? test(*state_, a) : cost_[a] == 0; }

  // The atoms reached, by cost, popped cheapest first and by atom within a cost, as a heap of
  // (cost, atom) pops them: buckets for the small costs (the unit costs of a group's relaxation
  // stay far below kBuckets), a heap beyond. On the paper suite's disrupted VL3 p191 h_add's
  // share of the run went from 21 % to 18 % with it (perf).
  class CostQueue {
   public:
    void clear();
    void push(std::uint64_t cost, std::size_t atom);
    std::optional<std::pair<std::uint64_t, std::size_t>> pop();

   private:
    static constexpr std::size_t kBuckets = 1 << 14;
    std::vector<std::vector<std::size_t>> buckets_;
    std::size_t current_ = 0;  // the bucket popped from
    std::size_t at_ = 0;       // the next of its atoms
    std::size_t pending_ = 0;
    using Item = std::pair<std::uint64_t, std::size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> beyond_;
  };

  const MacroTask& task_;
  NeedCounts counts_;
  CostQueue queue_;
  const State* state_ = nullptr;  // the state last evaluated
  std::size_t atoms_ = 0;
  // Of the atoms not holding in the state, except the numeric facts holding there (cost 0);
  // reset along `reached_` (the state's atoms, most of a large task's, are never written).
  IdVector<ground::AtomId, std::uint64_t> cost_;
  IdVector<ground::AtomId, std::optional<MacroId>> supporter_;  // the macro that gave the atom its cost
  std::vector<ground::AtomId> reached_;
  IdVector<MacroId, std::uint32_t> missing_;
  IdVector<MacroId, std::uint64_t> accumulated_;
};

}  // namespace dartplan::solve::search
