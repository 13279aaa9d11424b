#include <boost/program_options.hpp>
#include <iostream>

#include "arguments.hpp"
#include "commands.hpp"
#include "dartplan/io/task_summary.hpp"
#include "dartplan/pddl/parser.hpp"

namespace po = boost::program_options;

namespace dartplan::cli {

ExitCode run_check(const std::vector<std::string>& args) {
  po::options_description options("Options");
  options.add_options()("help,h", "show this help");
  const auto parsed = parse_command_line(
      args, options,
      {"check", "DOMAIN PROBLEM", "Parses and checks a PDDL domain and problem and prints a summary of them.",
       {"domain", "problem"}});
  if (!parsed) return ExitCode::kOk;
  const po::variables_map& vm = *parsed;
  const pddl::Domain domain = pddl::parse_domain_file(vm["domain"].as<std::string>());
  const pddl::Problem problem = pddl::parse_problem_file(domain, vm["problem"].as<std::string>());
  std::cout << io::format_summary(io::summarize(domain, problem));
  return ExitCode::kOk;
}

}  // namespace dartplan::cli
