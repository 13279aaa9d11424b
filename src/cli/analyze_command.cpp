#include <boost/program_options.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>

#include "arguments.hpp"
#include "commands.hpp"
#include "dartplan/pddl/errors.hpp"
#include "dartplan/pddl/parser.hpp"
#include "dartplan/railway/analysis.hpp"
#include "dartplan/validate/plan.hpp"
#include "dartplan/validate/validator.hpp"

namespace po = boost::program_options;

namespace dartplan::cli {

namespace {

// As the text prints it: in thousandths, the plans' own resolution (a delay of 70/1.1 minutes
// is 63.636, not 63.63636363636363).
double minutes(const Rational& r) { return std::round(r.to_double() * 1000) / 1000; }

// Extra actions against the nominal twin, as a fraction of its plan length.
double recovery_overhead(const railway::PlanAnalysis& a, const railway::PlanAnalysis& nominal) {
  if (nominal.plan_length == 0) return 0.0;
  return (static_cast<double>(a.plan_length) - static_cast<double>(nominal.plan_length)) /
         static_cast<double>(nominal.plan_length);
}

nlohmann::json to_json(const railway::PlanAnalysis& a, const std::optional<railway::PlanAnalysis>& nominal) {
  nlohmann::json j{{"makespan", minutes(a.makespan)},
                   {"plan_length", a.plan_length},
                   {"total_delay", minutes(a.total_delay)},
                   {"slowdown_delay", minutes(a.slowdown_delay)},
                   {"blockage_delay", minutes(a.blockage_delay)},
                   {"engine_failure_delay", minutes(a.engine_failure_delay)},
                   {"actions", a.actions}};
  nlohmann::json trains = nlohmann::json::array();
  for (const railway::TrainDelay& t : a.trains) {
    trains.push_back({{"train", t.train}, {"arrivals", t.arrivals}, {"delay", minutes(t.delay)}});
  }
  j["trains"] = trains;
  if (nominal) {
    j["nominal_makespan"] = minutes(nominal->makespan);
    j["nominal_plan_length"] = nominal->plan_length;
    j["recovery_overhead"] = recovery_overhead(a, *nominal);
  }
  return j;
}

}  // namespace

ExitCode run_analyze(const std::vector<std::string>& args) {
  po::options_description options("Options");
  options.add_options()("help,h", "show this help")(
      "nominal", po::value<std::vector<std::string>>()->multitoken(),
      "NOMINAL-PROBLEM NOMINAL-PLAN: the undisrupted twin, for the recovery overhead (extra actions)")(
      "json", "print the metrics as JSON");
  const auto parsed = parse_command_line(
      args, options,
      {"analyze", "DOMAIN PROBLEM PLAN [--nominal PROBLEM PLAN] [--json]",
       "The paper's railway plan metrics: makespan, plan length, total delay (train-minutes against\n"
       "the ideal schedule), slowdown, blockage and engine-failure delay; with the nominal twin, the\n"
       "recovery overhead. The plan is validated first (exit 6 if invalid). Definitions and the\n"
       "choices where the paper is ambiguous: src/railway/README.md.",
       {"domain", "problem", "plan"}});
  if (!parsed) return ExitCode::kOk;
  const po::variables_map& vm = *parsed;

  const pddl::Domain domain = pddl::parse_domain_file(vm["domain"].as<std::string>());
  // Parses and validates one problem's plan; nullopt (after saying why) if it is invalid.
  auto analyzed = [&](const std::string& problem_path, const std::string& plan_path) -> std::optional<railway::PlanAnalysis> {
    const pddl::Problem problem = pddl::parse_problem_file(domain, problem_path);
    const validate::Plan plan = validate::parse_plan_file(domain, problem, plan_path);
    const validate::ValidationReport report = validate::validate_plan(domain, problem, plan);
    if (!report.valid()) {
      std::cerr << plan_path << ": INVALID (" << validate::to_string(report.failure) << ")\n" << report.explanation << "\n";
      return std::nullopt;
    }
    try {
      return railway::analyze_plan(domain, problem, plan);
    } catch (const std::invalid_argument& error) {
      throw pddl::InputError(problem_path, error.what());
    }
  };
  const auto analysis = analyzed(vm["problem"].as<std::string>(), vm["plan"].as<std::string>());
  if (!analysis) return ExitCode::kInvalidPlan;
  std::optional<railway::PlanAnalysis> nominal;
  if (vm.count("nominal") != 0U) {
    const auto files = vm["nominal"].as<std::vector<std::string>>();
    if (files.size() != 2) throw UsageError("--nominal needs a problem and a plan");
    nominal = analyzed(files[0], files[1]);
    if (!nominal) return ExitCode::kInvalidPlan;
  }

  if (vm.count("json") != 0U) {
    std::cout << to_json(*analysis, nominal).dump(2) << "\n";
    return ExitCode::kOk;
  }
  const railway::PlanAnalysis& a = *analysis;
  std::cout << fmt::format(
      "makespan              {}\nplan length           {}\ntotal delay           {} train-minutes\n"
      "slowdown delay        {}\nblockage delay        {}\nengine-failure delay  {}\n",
      a.makespan.to_decimal(3), a.plan_length, a.total_delay.to_decimal(3), a.slowdown_delay.to_decimal(3),
      a.blockage_delay.to_decimal(3), a.engine_failure_delay.to_decimal(3));
  if (nominal) {
    const double overhead = recovery_overhead(a, *nominal);
    std::cout << fmt::format("recovery overhead     {:.1f}% ({} actions, nominal {})\n", overhead * 100, a.plan_length,
                             nominal->plan_length);
  }
  for (const railway::TrainDelay& t : a.trains) {
    std::cout << fmt::format("  {} delay {} over {} arrivals\n", t.train, t.delay.to_decimal(3), t.arrivals);
  }
  return ExitCode::kOk;
}

}  // namespace dartplan::cli
