#include <boost/program_options.hpp>

#include <fstream>
#include <iostream>

#include "arguments.hpp"
#include "commands.hpp"
#include "dartplan/pddl/errors.hpp"
#include "dartplan/pddl/parser.hpp"
#include "dartplan/railway/gantt.hpp"
#include "dartplan/validate/plan.hpp"

namespace po = boost::program_options;

namespace dartplan::cli {

ExitCode run_gantt(const std::vector<std::string>& args) {
  po::options_description options("Options");
  options.add_options()("help,h", "show this help")("out", po::value<std::string>(), "write the SVG here (default: stdout)");
  const auto parsed = parse_command_line(
      args, options,
      {"gantt", "DOMAIN PROBLEM PLAN [--out FILE.svg]",
       "Draws the plan (IPC format, or a POPF/OPTIC log) as an SVG Gantt chart: one row per train,\n"
       "engine and junction (the first argument of each action; a haul shows on the engine's and the\n"
       "train's rows), bars coloured by action name alike in every chart of a domain, with tooltips;\n"
       "the time axis in minutes for the railway domain, without a unit for others.",
       {"domain", "problem", "plan"}});
  if (!parsed) return ExitCode::kOk;
  const po::variables_map& vm = *parsed;
  const pddl::Domain domain = pddl::parse_domain_file(vm["domain"].as<std::string>());
  const pddl::Problem problem = pddl::parse_problem_file(domain, vm["problem"].as<std::string>());
  const validate::Plan plan = validate::parse_plan_file(domain, problem, vm["plan"].as<std::string>());
  const std::string svg = railway::gantt_svg(domain, problem, plan);
  if (vm.count("out") == 0U) {
    std::cout << svg;
    return ExitCode::kOk;
  }
  std::ofstream out(vm["out"].as<std::string>());
  out << svg;
  if (!out) throw pddl::FileError(vm["out"].as<std::string>(), "cannot write the chart");
  return ExitCode::kOk;
}

}  // namespace dartplan::cli
