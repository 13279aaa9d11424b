#pragma once

#include <string>

#include "dartplan/pddl/domain.hpp"
#include "dartplan/pddl/problem.hpp"
#include "dartplan/validate/plan.hpp"

namespace dartplan::railway {

// A Gantt chart of a plan as SVG: one row per object an action is about (its first argument:
// a train, an engine, a junction; a hauled train's row also shows its haul; a cleared segment
// gets a row of its own), a bar per action coloured by action, the time axis in minutes. Every
// bar carries a tooltip with the action and its times.
std::string gantt_svg(const pddl::Domain& domain, const pddl::Problem& problem, const validate::Plan& plan);

}  // namespace dartplan::railway
