#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "dartplan/pddl/domain.hpp"
#include "dartplan/pddl/problem.hpp"
#include "dartplan/pddl/source.hpp"
#include "dartplan/core/rational.hpp"

namespace dartplan::validate {

// One line of a temporal plan: `time: (action arg...) [duration]`.
struct PlanStep {
  Rational time;
  std::size_t action = 0;                 // index into Domain::actions
  std::vector<pddl::ObjectId> args;       // the action's parameters, in order
  std::optional<Rational> duration;       // durative actions only
  std::string duration_text;              // the duration as written
  pddl::SourceLoc loc;                    // the step's line in the plan file
};

struct Plan {
  std::shared_ptr<const pddl::SourceFile> source;
  std::vector<PlanStep> steps;
};

// Reads an IPC plan, or the output of a planner such as POPF or OPTIC: lines that are neither
// plan steps nor `;` comments separate blocks, and the last block of steps is the plan.
// A line that starts like a step (`12.5:`) but is malformed, names an unknown action or
// object, has the wrong number or types of arguments, or lacks (or has a needless) duration
// is an InputError at its position.
Plan parse_plan(const pddl::Domain& domain, const pddl::Problem& problem,
                std::shared_ptr<const pddl::SourceFile> file);
Plan parse_plan_file(const pddl::Domain& domain, const pddl::Problem& problem, const std::string& path);
Plan parse_plan_text(const pddl::Domain& domain, const pddl::Problem& problem, const std::string& text,
                     const std::string& name = "plan.txt");

// `(drive-train t1 a b broad)`.
std::string step_name(const pddl::Domain& domain, const pddl::Problem& problem, const PlanStep& step);

}  // namespace dartplan::validate
