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

// What a plan file holds: only the plan (blank lines and `;` comments aside: every other line
// is a step, as VAL reads it), or a planner's log (POPF's, OPTIC's): lines that are neither
// steps nor comments separate blocks, and the last block of steps is the plan.
enum class PlanText { kPlanOnly, kPlannerLog };

// Reads a plan. A step line (in a log: a line that starts like one, `12.5:`) that is
// malformed, has a negative time or duration, names an unknown action or object, has the
// wrong number or types of arguments, or lacks (or has a needless) duration is an InputError
// at its position; so is an empty file (the empty plan is a file with only a comment).
Plan parse_plan(const pddl::Domain& domain, const pddl::Problem& problem, std::shared_ptr<const pddl::SourceFile> file,
                PlanText form = PlanText::kPlanOnly);
Plan parse_plan_file(const pddl::Domain& domain, const pddl::Problem& problem, const std::string& path,
                     PlanText form = PlanText::kPlanOnly);
Plan parse_plan_text(const pddl::Domain& domain, const pddl::Problem& problem, const std::string& text,
                     const std::string& name = "plan.txt", PlanText form = PlanText::kPlanOnly);

// `(drive-train t1 a b broad)`.
std::string step_name(const pddl::Domain& domain, const pddl::Problem& problem, const PlanStep& step);

}  // namespace dartplan::validate
