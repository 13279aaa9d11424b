#include <boost/program_options.hpp>
#include <iostream>

#include "arguments.hpp"
#include "commands.hpp"
#include "dartplan/pddl/parser.hpp"
#include "dartplan/validate/plan.hpp"
#include "dartplan/validate/validator.hpp"

namespace po = boost::program_options;

namespace dartplan::cli {

namespace {

Rational positive_decimal(const std::string& text, const char* option) {
  const auto value = Rational::parse_decimal(text);
  if (!value || *value <= Rational(0)) {
    throw UsageError(std::string("--") + option + " needs a positive decimal number, not '" + text + "'");
  }
  return *value;
}

}  // namespace

ExitCode run_validate(const std::vector<std::string>& args) {
  po::options_description options("Options");
  options.add_options()("help,h", "show this help")
      ("epsilon", po::value<std::string>()->default_value("0.001"),
       "interfering happenings must be at least this far apart")
      ("tolerance", po::value<std::string>()->default_value("0.001"),
       "a duration may differ from the required one by strictly less than this")
      ("float-durations", "compare durations in IEEE double arithmetic, as VAL does (default: exactly)")
      ("planner-log", "PLAN is a planner's log (POPF's, OPTIC's): its last block of step lines is the plan, other lines are skipped")
      ("verbose,v", "print every happening and the state changes it makes");
  const auto parsed = parse_command_line(
      args, options,
      {"validate", "DOMAIN PROBLEM PLAN",
       "Checks a temporal plan (IPC format: every line a step, blank or a ';' comment; with\n"
       "--planner-log, a POPF/OPTIC log's last plan) against PDDL 2.1 semantics with\n"
       "epsilon-separation. Prints VALID and exits 0, or INVALID with the reason and exits 6; a\n"
       "line that is not a step is an input error at its line and column (exit 1). '-' reads\n"
       "the plan from standard input.",
       {"domain", "problem", "plan"}});
  if (!parsed) return ExitCode::kOk;
  const po::variables_map& vm = *parsed;

  validate::ValidatorOptions settings;
  settings.epsilon = positive_decimal(vm["epsilon"].as<std::string>(), "epsilon");
  settings.tolerance = positive_decimal(vm["tolerance"].as<std::string>(), "tolerance");
  settings.trace = vm.count("verbose") != 0U;
  settings.float_durations = vm.count("float-durations") != 0U;

  const pddl::Domain domain = pddl::parse_domain_file(vm["domain"].as<std::string>());
  const pddl::Problem problem = pddl::parse_problem_file(domain, vm["problem"].as<std::string>());
  const validate::Plan plan =
      validate::parse_plan_file(domain, problem, vm["plan"].as<std::string>(),
                                vm.count("planner-log") != 0U ? validate::PlanText::kPlannerLog : validate::PlanText::kPlanOnly);
  const validate::ValidationReport report = validate::validate_plan(domain, problem, plan, settings);
  for (const std::string& line : report.trace) std::cout << line << "\n";
  if (report.valid()) {
    std::cout << "VALID (makespan " << report.makespan.to_decimal(3) << ", " << report.actions << " actions";
    if (report.metric) std::cout << ", metric " << report.metric->to_decimal(3);
    std::cout << ")\n";
    return ExitCode::kOk;
  }
  std::cout << "INVALID (" << validate::to_string(report.failure) << ")\n" << report.explanation << "\n";
  return ExitCode::kInvalidPlan;
}

}  // namespace dartplan::cli
