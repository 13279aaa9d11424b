#pragma once

#include "dartplan/ground/ground_task.hpp"
#include "dartplan/pddl/domain.hpp"
#include "dartplan/pddl/problem.hpp"
#include "dartplan/core/rational.hpp"
#include "dartplan/solve/planner.hpp"

namespace dartplan::solve {

// A PlanChecker that prints the plan as the user will see it, reads it back and runs the
// independent validator on it, with durations compared exactly and again in doubles as VAL does.
PlanChecker validating_checker(const pddl::Domain& domain, const pddl::Problem& problem,
                               const ground::GroundTask& task, const Rational& epsilon);

}  // namespace dartplan::solve
