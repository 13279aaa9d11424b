#pragma once

// A goal group's actions without its far alternatives. A group plans with every action about
// its object and the shared ones its own actions reach; where other objects serve it (a
// broken-down train's rescue engines), each such object brings its own drives, and every
// heuristic call explores them all. On the paper suite's disrupted VL3 a broken-down train's
// group had 39 k actions, 37 k of them eight engines' drives, and took up to 9 s on an empty
// line where the others took 0.3 s. Its relaxed plan uses one engine: the focus keeps that one.

#include <vector>

#include "dartplan/ground/ground_task.hpp"
#include "dartplan/pddl/ids.hpp"
#include "macro_task.hpp"

namespace dartplan::solve::search {

// The actions of `macros` without those about a heavy object the relaxed plan from `state` to
// `goals` leaves out. Heavy: other than `object`, and mentioned by at least kHeavyOverMedian
// times as many macros as the median object they mention (an engine with its drives, not a
// point). Empty where that would not at least halve the macros (nothing to gain), or where the
// relaxation cannot reach the goals.
std::vector<ground::ActionId> focused_actions(const MacroTask& macros, pddl::ObjectId object,
                                              const std::vector<ground::Literal>& goals, const State& state);

}  // namespace dartplan::solve::search
