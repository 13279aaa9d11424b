// dartplan: argument dispatch to the subcommands, and the one place errors become exit codes.

#include <boost/program_options/errors.hpp>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "dartplan/exit_code.hpp"
#include "dartplan/io/diagnostics.hpp"
#include "dartplan/pddl/errors.hpp"
#include "dartplan/version.hpp"

namespace dartplan::cli {

const std::vector<Command>& commands() {
  static const std::vector<Command> kCommands{
      {"check", "parse and check a domain and problem, print a summary", run_check},
      {"solve", "find a validated temporal plan with the shortest makespan it can prove", run_solve},
      {"ground", "ground a task into happenings by relaxed reachability", run_ground},
      {"validate", "check a temporal plan against a domain and problem", run_validate},
      {"features", "which PDDL constructs each encoding and the search take (a Markdown table)", run_features},
      {"check-proof", "re-check an unsolvability certificate against a domain and problem", run_check_proof},
      {"analyze", "the paper's railway metrics of a plan: makespan, delays, recovery overhead", run_analyze},
      {"gantt", "draw a plan as a Gantt chart (SVG): a row per train, engine, junction", run_gantt},
      {"generate", "write railway instances: the paper's generator, route mode, its 200-instance suite", run_generate},
  };
  return kCommands;
}

namespace {

void print_help() {
  std::cout << "Usage: dartplan COMMAND [OPTIONS] ARGS...\n\n"
               "An SMT-based temporal planner for PDDL 2.1.\n\nCommands:\n";
  for (const Command& command : commands()) {
    std::cout << "  " << command.name << std::string(12 - std::string(command.name).size(), ' ')
              << command.summary << "\n";
  }
  std::cout << "\nOptions:\n  -h, --help     show this help (COMMAND --help for a command's)\n"
               "  --version      print the version\n\n"
               "Exit codes: 0 ok, 1 input error, 2 usage error, 3 proven unsolvable,\n"
               "4 no plan within the limits, 5 internal plan-validation failure, 6 invalid plan\n"
               "(check-proof: the certificate proves nothing), 70 internal error (a bug).\n";
}

ExitCode dispatch(const std::vector<std::string>& args) {
  if (args.empty()) throw UsageError("no command given");
  const std::string& first = args.front();
  if (first == "--help" || first == "-h" || first == "help") {
    print_help();
    return ExitCode::kOk;
  }
  if (first == "--version") {
    std::cout << "dartplan " << kVersion << "\n";
    return ExitCode::kOk;
  }
  for (const Command& command : commands()) {
    if (first == command.name) return command.run({args.begin() + 1, args.end()});
  }
  throw UsageError("unknown command '" + first + "'");
}

}  // namespace
}  // namespace dartplan::cli

int main(int argc, char** argv) {
  using dartplan::ExitCode;
  using dartplan::to_int;
  try {
    return to_int(dartplan::cli::dispatch(std::vector<std::string>(argv + 1, argv + argc)));
  } catch (const dartplan::cli::LeaveNow& leave) {
    std::cout.flush();
    std::cerr.flush();
    std::_Exit(to_int(leave.code));
  } catch (const dartplan::pddl::InputError& error) {
    std::cerr << dartplan::io::format_diagnostic(error);
    return to_int(ExitCode::kInputError);
  } catch (const dartplan::cli::UsageError& error) {
    std::cerr << "dartplan: " << error.what() << "\nTry 'dartplan --help'.\n";
    return to_int(ExitCode::kUsageError);
  } catch (const boost::program_options::error& error) {
    std::cerr << "dartplan: " << error.what() << "\nTry 'dartplan --help'.\n";
    return to_int(ExitCode::kUsageError);
  } catch (const std::bad_alloc&) {
    std::cerr << "dartplan: out of memory\n";
    return to_int(ExitCode::kNoPlanInLimits);
  } catch (const std::exception& error) {
    std::cerr << "dartplan: internal error: " << error.what() << "\n";
    return to_int(ExitCode::kInternalError);
  }
}
