#include <boost/program_options.hpp>
#include <iostream>

#include "commands.hpp"
#include "dartplan/io/task_summary.hpp"
#include "dartplan/pddl/parser.hpp"

namespace po = boost::program_options;

namespace dartplan::cli {

ExitCode run_check(const std::vector<std::string>& args) {
  po::options_description options("Options");
  options.add_options()("help,h", "show this help");
  po::options_description hidden;
  hidden.add_options()("domain", po::value<std::string>())("problem", po::value<std::string>());
  po::options_description all;
  all.add(options).add(hidden);
  po::positional_options_description positional;
  positional.add("domain", 1).add("problem", 1);

  po::variables_map vm;
  po::store(po::command_line_parser(args).options(all).positional(positional).run(), vm);
  if (vm.count("help") != 0U) {
    std::cout << "Usage: dartplan check DOMAIN PROBLEM\n\n"
                 "Parses and checks a PDDL domain and problem and prints a summary of them.\n\n"
              << options;
    return ExitCode::kOk;
  }
  if (vm.count("domain") == 0U || vm.count("problem") == 0U) {
    throw UsageError("check needs a DOMAIN and a PROBLEM file");
  }
  const pddl::Domain domain = pddl::parse_domain_file(vm["domain"].as<std::string>());
  const pddl::Problem problem = pddl::parse_problem_file(domain, vm["problem"].as<std::string>());
  std::cout << io::format_summary(io::summarize(domain, problem));
  return ExitCode::kOk;
}

}  // namespace dartplan::cli
