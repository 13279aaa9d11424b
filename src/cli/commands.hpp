#pragma once

// The subcommands of `dartplan`. Each parses its own arguments (throwing UsageError or a
// boost::program_options error on bad ones) and returns the exit code; main() catches.

#include <stdexcept>
#include <string>
#include <vector>

#include "dartplan/exit_code.hpp"

namespace dartplan::cli {

class UsageError : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Thrown by a command that is done but leaves a thread running (a solver that ignored its
// interrupt): main() leaves the process at once with this code, without destructors that the
// running thread might still need.
struct LeaveNow {
  ExitCode code;
};

struct Command {
  const char* name;
  const char* summary;
  ExitCode (*run)(const std::vector<std::string>& args);
};

ExitCode run_analyze(const std::vector<std::string>& args);
ExitCode run_check(const std::vector<std::string>& args);
ExitCode run_check_proof(const std::vector<std::string>& args);
ExitCode run_gantt(const std::vector<std::string>& args);
ExitCode run_features(const std::vector<std::string>& args);
ExitCode run_generate(const std::vector<std::string>& args);
ExitCode run_ground(const std::vector<std::string>& args);
ExitCode run_solve(const std::vector<std::string>& args);
ExitCode run_validate(const std::vector<std::string>& args);

// Every subcommand, in the order `dartplan --help` lists them.
const std::vector<Command>& commands();

}  // namespace dartplan::cli
