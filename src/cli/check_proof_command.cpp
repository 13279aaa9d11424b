#include <boost/program_options.hpp>
#include <iostream>

#include "arguments.hpp"
#include "commands.hpp"
#include "dartplan/ground/grounder.hpp"
#include "dartplan/pddl/parser.hpp"
#include "dartplan/validate/certificate_checker.hpp"

namespace po = boost::program_options;

namespace dartplan::cli {

ExitCode run_check_proof(const std::vector<std::string>& args) {
  po::options_description options("Options");
  options.add_options()("help,h", "show this help");
  const auto parsed = parse_command_line(
      args, options,
      {"check-proof", "DOMAIN PROBLEM CERTIFICATE",
       "Re-checks an unsolvability certificate (what `solve --proof FILE` writes) against a task,\n"
       "without the prover's code: the listed abstract states must include the initial state,\n"
       "be closed under every snap action of the task and miss the goal, and the exclusive groups\n"
       "they rest on must hold. Prints UNSOLVABLE and exits 0 when the certificate proves that\n"
       "no plan exists, or NOT PROVEN with the reason and exits 6; a malformed certificate is an\n"
       "input error at its line and column (exit 1). '-' reads the certificate from standard input.",
       {"domain", "problem", "certificate"}});
  if (!parsed) return ExitCode::kOk;
  const po::variables_map& vm = *parsed;
  const pddl::Domain domain = pddl::parse_domain_file(vm["domain"].as<std::string>());
  const pddl::Problem problem = pddl::parse_problem_file(domain, vm["problem"].as<std::string>());
  const ground::GroundTask task = ground::ground(domain, problem);
  const validate::CertificateVerdict verdict = validate::check_certificate_file(task, vm["certificate"].as<std::string>());
  if (verdict.proves) {
    std::cout << "UNSOLVABLE (certificate checked: " << verdict.reason << ")\n";
    return ExitCode::kOk;
  }
  std::cout << "NOT PROVEN\n" << verdict.reason << "\n";
  return ExitCode::kInvalidPlan;
}

}  // namespace dartplan::cli
