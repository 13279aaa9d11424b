#pragma once

// The paper's plan metrics for the DART domain (its Definitions of makespan, total delay and
// the delay decomposition), computed exactly from a plan and its problem. Where the paper is
// ambiguous the choice is stated in src/railway/README.md ("Plan analysis").

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "dartplan/pddl/domain.hpp"
#include "dartplan/pddl/problem.hpp"
#include "dartplan/core/rational.hpp"
#include "dartplan/validate/plan.hpp"

namespace dartplan::railway {

struct TrainDelay {
  std::string train;
  std::size_t arrivals = 0;  // track points reached
  Rational delay;            // summed over its arrivals, minutes
};

struct PlanAnalysis {
  Rational makespan;
  std::size_t plan_length = 0;
  std::map<std::string, std::size_t> actions;  // by action name
  Rational total_delay;           // train-minutes
  Rational slowdown_delay;        // minutes
  Rational blockage_delay;        // minutes
  Rational engine_failure_delay;  // minutes
  std::vector<TrainDelay> trains;
};

// Throws std::invalid_argument if the plan uses an action the DART domain lacks or a value the
// problem does not define.
PlanAnalysis analyze_plan(const pddl::Domain& domain, const pddl::Problem& problem, const validate::Plan& plan);

}  // namespace dartplan::railway
