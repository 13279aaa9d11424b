#include <boost/program_options.hpp>
#include <fmt/format.h>

#include <chrono>
#include <iostream>

#include "arguments.hpp"
#include "commands.hpp"
#include "dartplan/ground/grounder.hpp"
#include "dartplan/io/diagnostics.hpp"
#include "dartplan/io/ground_printer.hpp"
#include "dartplan/pddl/parser.hpp"
#include "dartplan/solve/feature_table.hpp"
#include "dartplan/core/resource_usage.hpp"

namespace po = boost::program_options;

namespace dartplan::cli {

ExitCode run_ground(const std::vector<std::string>& args) {
  po::options_description options("Options");
  options.add_options()("help,h", "show this help")(
      "stats", "print sizes (atoms, actions per schema, happenings), time and peak memory of each phase")(
      "dump", "print the ground task: atoms, fluents, actions with their happenings, goal");
  const auto parsed = parse_command_line(
      args, options,
      {"ground", "DOMAIN PROBLEM [--stats] [--dump]",
       "Grounds a task by relaxed reachability into the happenings the planner encodes.\n"
       "Exit code 3 if the goal is unreachable even in the relaxation (no plan exists).",
       {"domain", "problem"}});
  if (!parsed) return ExitCode::kOk;
  const po::variables_map& vm = *parsed;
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
    // The constructs that decide which encodings can take the task (`dartplan features`).
    for (const ground::FeatureUse& use : ground::task_features(task)) {
      std::cout << fmt::format("uses {} (first in {}): taken by {}\n", ground::to_string(use.feature), use.where,
                               solve::parts_taking(use.feature));
    }
  }
  if (task.solvable_in_relaxation()) return ExitCode::kOk;
  std::cerr << "unsolvable: the goal cannot be reached even ignoring delete effects; unreachable goal atoms:";
  for (const ground::GroundAtom& atom : task.unreachable_goal_atoms) std::cerr << " " << ground::atom_name(task, atom);
  std::cerr << "\n";
  return ExitCode::kUnsolvable;
}

}  // namespace dartplan::cli
