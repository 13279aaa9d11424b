#include "group_focus.hpp"

#include <algorithm>
#include <cstddef>

#include "relaxed_heuristic.hpp"

namespace dartplan::solve::search {

namespace {

// Points are mentioned by a few dozen of a train's drives, an engine by thousands.
constexpr std::size_t kHeavyOverMedian = 8;

// By object index: how many macros mention the object (once each, however many times).
std::vector<std::size_t> mentions(const MacroTask& macros) {
  const ground::GroundTask& task = macros.task();
  std::vector<std::size_t> out(task.problem->objects.size(), 0);
  std::vector<pddl::ObjectId> args;
  for (const MacroAction& m : macros.macros()) {
    args = task.action(m.action).args;
    std::sort(args.begin(), args.end());
    args.erase(std::unique(args.begin(), args.end()), args.end());
    for (const pddl::ObjectId o : args) ++out[o.index()];
  }
  return out;
}

}  // namespace

std::vector<ground::ActionId> focused_actions(const MacroTask& macros, pddl::ObjectId object,
                                              const std::vector<ground::Literal>& goals, const State& state) {
  const ground::GroundTask& task = macros.task();
  const std::vector<std::size_t> count = mentions(macros);
  std::vector<std::size_t> mentioned;
  for (const std::size_t c : count) {
    if (c > 0) mentioned.push_back(c);
  }
  if (mentioned.empty()) return {};
  std::nth_element(mentioned.begin(), mentioned.begin() + static_cast<std::ptrdiff_t>(mentioned.size() / 2), mentioned.end());
  const std::size_t median = mentioned[mentioned.size() / 2];
  std::vector<bool> heavy(count.size(), false);
  bool any_heavy = false;
  for (std::size_t o = 0; o < count.size(); ++o) {
    heavy[o] = o != object.index() && count[o] >= kHeavyOverMedian * median;
    any_heavy = any_heavy || heavy[o];
  }
  if (!any_heavy) return {};
  RelaxedHeuristic heuristic(macros);
  IdVector<MacroId, bool> in_plan;
  if (!heuristic.relaxed_plan(state, {ground::Conjunction{goals, {}, {}}}, &in_plan)) return {};
  for (const MacroId m : macros.macros().ids()) {
    if (!in_plan[m]) continue;
    for (const pddl::ObjectId o : task.action(macros.macro(m).action).args) heavy[o.index()] = false;
  }
  std::vector<ground::ActionId> kept;
  for (const MacroAction& m : macros.macros()) {
    const std::vector<pddl::ObjectId>& args = task.action(m.action).args;
    if (std::none_of(args.begin(), args.end(), [&](pddl::ObjectId o) { return heavy[o.index()]; })) kept.push_back(m.action);
  }
  if (2 * kept.size() > macros.macros().size()) return {};
  return kept;
}

}  // namespace dartplan::solve::search
