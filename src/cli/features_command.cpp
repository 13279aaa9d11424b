#include <iostream>

#include "arguments.hpp"
#include "commands.hpp"
#include "dartplan/solve/feature_table.hpp"

namespace po = boost::program_options;

namespace dartplan::cli {

ExitCode run_features(const std::vector<std::string>& args) {
  po::options_description options("Options");
  options.add_options()("help,h", "show this help");
  const auto parsed = parse_command_line(
      args, options,
      {"features", "",
       "Prints which PDDL constructs each encoding and the search take, as a Markdown table made\n"
       "from their declarations (the README's table is this output).",
       {}});
  if (!parsed) return ExitCode::kOk;
  std::cout << solve::feature_table_markdown();
  return ExitCode::kOk;
}

}  // namespace dartplan::cli
