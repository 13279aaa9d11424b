#include "dartplan/solve/plan_validation.hpp"

#include <exception>
#include <optional>
#include <system_error>
#include <thread>

#include "dartplan/validate/plan.hpp"
#include "dartplan/validate/validator.hpp"

namespace dartplan::solve {

namespace {

std::string failure_of(const pddl::Domain& domain, const pddl::Problem& problem, const validate::Plan& parsed,
                       const Rational& epsilon, bool float_durations, const std::string& text) {
  validate::ValidatorOptions options;
  options.epsilon = epsilon;
  options.float_durations = float_durations;
  const validate::ValidationReport report = validate::validate_plan(domain, problem, parsed, options);
  if (report.valid()) return {};
  return std::string(float_durations ? "(durations in doubles, as VAL) " : "") + to_string(report.failure) + ": " +
         report.explanation + "\n" + text;
}

}  // namespace

PlanChecker validating_checker(const pddl::Domain& domain, const pddl::Problem& problem,
                               const ground::GroundTask& task, const Rational& epsilon) {
  return [&domain, &problem, &task, epsilon](const TimedPlan& plan) -> std::string {
    const std::string text = plan_text(task, plan);
    const validate::Plan parsed = validate::parse_plan_text(domain, problem, text, "planned");
    // The two checks read the same inputs and nothing else: the one in doubles runs on a second
    // thread where one can be had (a plan of the paper suite's VL3, 27 k actions, took 1.6 s
    // each). The exact check's failure is the one reported where both fail.
    std::optional<std::string> in_doubles;
    std::exception_ptr error;
    std::thread beside;
    try {
      beside = std::thread([&] {
        try {
          in_doubles = failure_of(domain, problem, parsed, epsilon, true, text);
        } catch (...) {
          error = std::current_exception();
        }
      });
    } catch (const std::system_error&) {  // no thread to be had: one after the other
    }
    std::string exact;
    try {
      exact = failure_of(domain, problem, parsed, epsilon, false, text);
    } catch (...) {
      if (beside.joinable()) beside.join();
      throw;
    }
    if (beside.joinable()) beside.join();
    if (!exact.empty()) return exact;
    if (error) std::rethrow_exception(error);
    return in_doubles ? *in_doubles : failure_of(domain, problem, parsed, epsilon, true, text);
  };
}

}  // namespace dartplan::solve
