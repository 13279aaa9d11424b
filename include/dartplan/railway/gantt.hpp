#pragma once

#include <string>

#include "dartplan/pddl/domain.hpp"
#include "dartplan/pddl/problem.hpp"
#include "dartplan/validate/plan.hpp"

namespace dartplan::railway {

// A Gantt chart of a plan as SVG: one row per object an action is about (its first argument:
// a train, an engine, a junction; in the railway domain a hauled train's row also shows its
// haul and a cleared segment gets a row of its own), a bar per action with a colour per action
// name (by its place in the domain: alike in every chart of that domain) and a short label
// (where a railway move goes; elsewhere the other arguments), the time axis on top and, for
// tall charts, below too, in minutes for the railway domain and without a unit elsewhere (PDDL
// has none). Every bar carries a tooltip with the action and its times.
std::string gantt_svg(const pddl::Domain& domain, const pddl::Problem& problem, const validate::Plan& plan);

}  // namespace dartplan::railway
