#include "group_estimates.hpp"

#include <algorithm>

namespace dartplan::solve::search {

using ground::AtomId;

GroupEstimates::GroupEstimates(const MacroTask& macros, const std::vector<ground::Literal>& goals)
    : macros_(macros), goal_{ground::Conjunction{goals, {}, {}}}, heuristic_(macros), remaining_(macros) {
  // Both estimates read a state's atoms only where a macro needs one (its count of missing
  // needs, the costs along the relaxed plan) or the goal does; an atom only added changes
  // nothing they return.
  const std::size_t atoms = macros.task().atoms.size();
  std::vector<bool> read(atoms, false);
  for (const MacroAction& m : macros.macros()) {
    for (const AtomId a : m.relaxed_needs) {
      if (a.index() < atoms) read[a.index()] = true;
    }
  }
  for (const ground::Literal& l : goals) read[l.atom.index()] = true;
  for (std::size_t a = 0; a < atoms; ++a) {
    if (read[a]) read_.emplace_back(a);
  }
}

GroupEstimates::Key GroupEstimates::key_of(const State& s) const {
  Key key((read_.size() + 63) / 64, 0);
  for (std::size_t i = 0; i < read_.size(); ++i) {
    if (test(s, read_[i])) key[i / 64] |= std::uint64_t{1} << (i % 64);
  }
  // The words naming tracked fluents' values, where there are any.
  key.insert(key.end(), s.begin() + static_cast<std::ptrdiff_t>(macros_.atom_words()), s.end());
  return key;
}

const std::optional<GroupEstimates::RelaxedPlan>& GroupEstimates::relaxed_plan(const State& s) {
  Key key = key_of(s);
  if (const auto known = plans_.find(key); known != plans_.end()) return known->second;
  IdVector<MacroId, bool> marks;
  std::optional<RelaxedPlan> plan;
  if (const std::optional<std::uint64_t> size =
          heuristic_.relaxed_plan(s, goal_, &marks, RelaxedHeuristic::Marks::kFirstLayer)) {
    plan.emplace();
    plan->size = *size;
    for (const MacroId m : macros_.macros().ids()) {
      if (marks[m]) plan->helpful.push_back(m);
    }
  }
  if (!room_left()) {
    scratch_ = std::move(plan);
    return scratch_;
  }
  remembered_words_ += key.size() + (plan ? plan->helpful.size() + 1 : 0);
  return plans_.emplace(std::move(key), std::move(plan)).first->second;
}

std::optional<std::int64_t> GroupEstimates::time_to_goal(const State& s) {
  Key key = key_of(s);
  if (const auto known = times_.find(key); known != times_.end()) return known->second;
  const std::optional<std::int64_t> time = remaining_.time_to_goal(s, goal_);
  if (room_left()) {
    remembered_words_ += key.size();
    times_.emplace(std::move(key), time);
  }
  return time;
}

}  // namespace dartplan::solve::search
