#include <boost/program_options.hpp>
#include <fmt/format.h>

#include <chrono>
#include <iostream>

#include "commands.hpp"
#include "dartplan/ground/grounder.hpp"
#include "dartplan/io/diagnostics.hpp"
#include "dartplan/io/ground_printer.hpp"
#include "dartplan/pddl/parser.hpp"
#include "dartplan/resource_usage.hpp"

namespace po = boost::program_options;

namespace dartplan::cli {

ExitCode run_ground(const std::vector<std::string>& args) {
  po::options_description options("Options");
  options.add_options()("help,h", "show this help")(
      "stats", "print sizes (atoms, actions per schema, happenings), time and peak memory of each phase")(
      "dump", "print the ground task: atoms, fluents, actions with their happenings, goal");
  po::options_description hidden;
  hidden.add_options()("domain", po::value<std::string>())("problem", po::value<std::string>());
  po::options_description all;
  all.add(options).add(hidden);
  po::positional_options_description positional;
  positional.add("domain", 1).add("problem", 1);

  po::variables_map vm;
  po::store(po::command_line_parser(args).options(all).positional(positional).run(), vm);
  if (vm.count("help") != 0U) {
    std::cout << "Usage: dartplan ground DOMAIN PROBLEM [--stats] [--dump]\n\n"
                 "Grounds a task by relaxed reachability into the happenings the planner encodes.\n"
                 "Exit code 3 if the goal is unreachable even in the relaxation (no plan exists).\n\n"
              << options;
    return ExitCode::kOk;
  }
  if (vm.count("domain") == 0U || vm.count("problem") == 0U) {
    throw UsageError("ground needs a DOMAIN and a PROBLEM file");
  }
  const auto parse_start = std::chrono::steady_clock::now();
  const pddl::Domain domain = pddl::parse_domain_file(vm["domain"].as<std::string>());
  const pddl::Problem problem = pddl::parse_problem_file(domain, vm["problem"].as<std::string>());
  const std::chrono::duration<double> parse_time = std::chrono::steady_clock::now() - parse_start;
  const std::size_t parse_peak = peak_memory_bytes();
  ground::GroundingStats stats;
  const ground::GroundTask task = ground::ground(domain, problem, &stats);
  stats.phases.insert(stats.phases.begin(), {"parse", parse_time.count(), parse_peak});
  for (const ground::GroundingWarning& warning : stats.warnings) {
    std::cerr << io::format_warning(warning.loc, fmt::format("{} ({} in all)", warning.message, warning.count));
  }

  if (vm.count("dump") != 0U) std::cout << io::format_ground_task(task);
  if (vm.count("stats") != 0U) {
    std::cout << io::format_grounding_stats(task, stats);
  } else if (vm.count("dump") == 0U) {
    std::cout << fmt::format("{} atoms, {} fluents, {} ground actions, {} happenings\n", task.atoms.size(),
                             task.fluents.size(), task.actions.size(), task.happenings.size());
  }
  if (task.solvable_in_relaxation()) return ExitCode::kOk;
  std::cerr << "unsolvable: the goal cannot be reached even ignoring delete effects; unreachable goal atoms:";
  for (const ground::GroundAtom& atom : task.unreachable_goal_atoms) std::cerr << " " << ground::atom_name(task, atom);
  std::cerr << "\n";
  return ExitCode::kUnsolvable;
}

}  // namespace dartplan::cli
