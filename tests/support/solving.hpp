#pragma once

// Solving a problem in a test: parse, ground, simplify, solve with every plan validated as
// printed, and keep everything the assertions look at.

#include <memory>
#include <string>

#include "dartplan/ground/grounder.hpp"
#include "dartplan/ground/simplifier.hpp"
#include "dartplan/pddl/parser.hpp"
#include "dartplan/solve/plan_validation.hpp"
#include "dartplan/solve/planner.hpp"

namespace dartplan::testing {

struct Solved {
  pddl::Domain domain;
  pddl::Problem problem;
  ground::GroundTask task;
  solve::SolveResult result;
  std::string text;  // the plan as printed
};

// The problem comes from `problem_path` if it is not empty, else from `problem_text`.
inline std::unique_ptr<Solved> solve_problem(pddl::Domain domain, const std::string& problem_text,
                                             const std::string& problem_path, const solve::SolveOptions& options) {
  auto s = std::make_unique<Solved>();
  s->domain = std::move(domain);
  s->problem = problem_path.empty() ? pddl::parse_problem_text(s->domain, problem_text)
                                    : pddl::parse_problem_file(s->domain, problem_path);
  s->task = ground::simplify(ground::ground(s->domain, s->problem));
  solve::SolveObserver quiet;
  solve::Planner planner(s->task, options, quiet, solve::validating_checker(s->domain, s->problem, s->task, options.epsilon));
  s->result = planner.solve();
  s->text = solve::plan_text(s->task, s->result.plan);
  return s;
}

}  // namespace dartplan::testing
