#include "dartplan/solve/plan_validation.hpp"

#include "dartplan/validate/plan.hpp"
#include "dartplan/validate/validator.hpp"

namespace dartplan::solve {

PlanChecker validating_checker(const pddl::Domain& domain, const pddl::Problem& problem,
                               const ground::GroundTask& task, const Rational& epsilon) {
  return [&domain, &problem, &task, epsilon](const TimedPlan& plan) -> std::string {
    const std::string text = plan_text(task, plan);
    const validate::Plan parsed = validate::parse_plan_text(domain, problem, text, "planned");
    for (const bool float_durations : {false, true}) {
      validate::ValidatorOptions options;
      options.epsilon = epsilon;
      options.float_durations = float_durations;
      const validate::ValidationReport report = validate::validate_plan(domain, problem, parsed, options);
      if (!report.valid()) {
        return std::string(float_durations ? "(durations in doubles, as VAL) " : "") + to_string(report.failure) +
               ": " + report.explanation + "\n" + text;
      }
    }
    return {};
  };
}

}  // namespace dartplan::solve
