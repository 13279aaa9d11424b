#include <boost/program_options.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "arguments.hpp"
#include "commands.hpp"
#include "dartplan/pddl/errors.hpp"
#include "dartplan/railway/generator.hpp"
#include "dartplan/railway/pddl_writer.hpp"

namespace po = boost::program_options;

namespace dartplan::cli {

namespace {

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw pddl::FileError(path, "cannot write the instance");
}

std::string stats_csv_header() {
  return "instance,group,kind,trains,stations,points,junctions,segments,blocked_trains,blocked_tracks,engine_failures,"
         "slowdowns,engines,stops,network_km\n";
}

std::string stats_csv_row(const std::string& name, const std::string& group, const std::string& kind,
                          const railway::InstanceStats& s) {
  return fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{:.1f}\n", name, group, kind, s.trains, s.stations, s.points,
                     s.junctions, s.segments, s.blocked_trains, s.blocked_tracks, s.engine_failures, s.slowdowns,
                     s.engines, s.stops, s.network_km);
}

std::string stats_text(const railway::InstanceStats& s) {
  return fmt::format(
      "trains {}\nstations {}\ntrack points {}\njunctions {}\nsegments {}\nblocked trains {}\nblocked tracks {}\n"
      "engine failures {}\nslowdowns {}\nauxiliary engines {}\nstops {}\nnetwork km {:.1f}\n",
      s.trains, s.stations, s.points, s.junctions, s.segments, s.blocked_trains, s.blocked_tracks, s.engine_failures,
      s.slowdowns, s.engines, s.stops, s.network_km);
}

// A generated instance that fails its own check is a generator bug, not bad input.
void require_feasible(const railway::Instance& instance) {
  const std::string problem = railway::feasibility_problem(instance);
  if (!problem.empty()) throw std::logic_error("generated instance " + instance.name + " is infeasible: " + problem);
}

// Per kind and scale group, the range (min-max) of each column: the paper's two tables.
std::string suite_table(const std::vector<railway::SuiteEntry>& suite, const std::vector<railway::InstanceStats>& stats) {
  std::string out =
      "| kind | group | instances | trains | stations | points | junctions | blocked trains | blocked tracks | "
      "engine failures | slowdowns | aux. engines |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t first = 0; first < suite.size(); first += 10) {
    auto range = [&](auto field) {
      std::size_t lo = SIZE_MAX, hi = 0;
      for (std::size_t i = first; i < first + 10 && i < suite.size(); ++i) {
        lo = std::min(lo, field(stats[i]));
        hi = std::max(hi, field(stats[i]));
      }
      return fmt::format("{}-{}", lo, hi);
    };
    const railway::SuiteEntry& e = suite[first];
    out += fmt::format("| {} | {} | {}-{} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
                       e.disrupted ? "disrupted" : "nominal", e.group, e.name, suite[std::min(first + 9, suite.size() - 1)].name,
                       range([](const railway::InstanceStats& s) { return s.trains; }),
                       range([](const railway::InstanceStats& s) { return s.stations; }),
                       range([](const railway::InstanceStats& s) { return s.points; }),
                       range([](const railway::InstanceStats& s) { return s.junctions; }),
                       range([](const railway::InstanceStats& s) { return s.blocked_trains; }),
                       range([](const railway::InstanceStats& s) { return s.blocked_tracks; }),
                       range([](const railway::InstanceStats& s) { return s.engine_failures; }),
                       range([](const railway::InstanceStats& s) { return s.slowdowns; }),
                       range([](const railway::InstanceStats& s) { return s.engines; }));
  }
  return out;
}

ExitCode write_suite(const std::string& dir, std::uint64_t seed) {
  std::filesystem::create_directories(dir + "/nominal");
  std::filesystem::create_directories(dir + "/disrupted");
  std::string csv = stats_csv_header();
  const std::vector<railway::SuiteEntry> suite = railway::paper_suite(seed);
  std::vector<railway::InstanceStats> stats;
  for (const railway::SuiteEntry& entry : suite) {
    railway::Instance instance;
    try {
      instance = railway::generate_nominal(entry.nominal);
      if (entry.disrupted) railway::add_disruptions(instance, entry.disruptions, entry.nominal.seed + 500);
    } catch (const std::invalid_argument& error) {
      throw std::logic_error("the suite's " + entry.name + ": " + error.what());  // its counts are ours
    }
    instance.name = entry.name;
    require_feasible(instance);
    const std::string kind = entry.disrupted ? "disrupted" : "nominal";
    write_file(dir + "/" + kind + "/" + entry.name + ".pddl", railway::write_problem(instance));
    stats.push_back(railway::instance_stats(instance));
    csv += stats_csv_row(entry.name, entry.group, kind, stats.back());
  }
  write_file(dir + "/suite.csv", csv);
  std::cout << suite_table(suite, stats);
  std::cerr << "wrote 200 instances to " << dir << "/nominal and " << dir << "/disrupted, their characteristics to "
            << dir << "/suite.csv\n";
  return ExitCode::kOk;
}

}  // namespace

ExitCode run_generate(const std::vector<std::string>& args) {
  po::options_description options("Options");
  options.add_options()("help,h", "show this help")(
      "mode", po::value<std::string>()->default_value("nominal"), "nominal (the paper's generator) or route")(
      "seed", po::value<std::uint64_t>()->default_value(1), "random seed; the same seed gives the same instance everywhere")(
      "name", po::value<std::string>(), "the problem's name (default: from the mode and seed)")(
      "trains", ranged<std::size_t>("trains", 1, 10000), "trains (nominal default 3, route default 6)")(
      "stations", ranged<std::size_t>("stations", 1, 10000)->default_value(5), "nominal: stations")(
      "points", ranged<std::size_t>("points", 1, 1000000)->default_value(50), "nominal: track points before disruptions")(
      "junctions", ranged<std::size_t>("junctions", 0, 10000)->default_value(2), "nominal: junctions (turnouts; two per passing loop)")(
      "blocked-trains", ranged<std::size_t>("blocked-trains", 0, 10000)->default_value(0), "trains blocked at their origin")(
      "blocked-tracks", ranged<std::size_t>("blocked-tracks", 0, 10000)->default_value(0), "blocked segments (never cutting a route)")(
      "slowdowns", ranged<std::size_t>("slowdowns", 0, 100000)->default_value(0), "segments with a slowdown")(
      "engine-failures", ranged<std::size_t>("engine-failures", 0, 10000)->default_value(0), "trains with a failed engine (one rescue engine each)")(
      "loops", ranged<std::size_t>("loops", 1, 10000)->default_value(6), "route: passing loops (a station at each)")(
      "stops", ranged<std::size_t>("stops", 0, 10000)->default_value(2), "route: boarding stations per train")(
      "segment-points", ranged<std::size_t>("segment-points", 0, 10000)->default_value(1), "route: plain points between loops (line length)")(
      "infeasible", po::value<std::string>(),
      "make the instance unsolvable: cut-route (a train's only way out blocked, not clearable), wrong-gauge-rescue, "
      "or, in route mode, deadlock (two broad-gauge trains head-on, every siding meter only)")(
      "feasible-twin", "with --infeasible deadlock: the solvable twin (the first loop's siding dual gauge)")(
      "suite", po::value<std::string>(), "paper: write the 200-instance suite p1..p200 into --out DIR")(
      "out", po::value<std::string>(), "write the problem to this file (the suite: into this directory)")(
      "stats", "print the instance's characteristics (the columns of the paper's tables) to stderr");
  const auto parsed = parse_command_line(
      args, options,
      {"generate", "[--mode nominal|route] [--seed S] [counts...] [--stats] [--out FILE] | --suite paper --out DIR",
       "Writes a railway problem for domains/railway/domain.pddl: the paper's GenerateNominal (a dual-gauge\n"
       "corridor, stations on spurs, passing loops, trains between stations) with GenerateDisrupted's\n"
       "disruptions, or a route through passing loops with trains from both ends. Every instance is checked\n"
       "to be solvable (unless --infeasible). See src/railway/README.md.",
       {}});
  if (!parsed) return ExitCode::kOk;
  const po::variables_map& vm = *parsed;
  const std::uint64_t seed = vm["seed"].as<std::uint64_t>();
  auto count = [&](const char* name) { return vm[name].as<std::size_t>(); };

  if (vm.count("suite") != 0U) {
    if (vm["suite"].as<std::string>() != "paper") throw UsageError("unknown suite '" + vm["suite"].as<std::string>() + "' (known: paper)");
    if (vm.count("out") == 0U) throw UsageError("--suite needs --out DIR");
    return write_suite(vm["out"].as<std::string>(), seed);
  }

  const std::string mode = vm["mode"].as<std::string>();
  railway::Instance instance;
  try {
    if (mode == "nominal") {
      const std::size_t trains = vm.count("trains") != 0U ? count("trains") : 3;
      instance = railway::generate_nominal({trains, count("stations"), count("points"), count("junctions"), seed});
    } else if (mode == "route") {
      const std::size_t trains = vm.count("trains") != 0U ? count("trains") : 6;
      instance = railway::generate_route({count("loops"), trains, count("stops"), count("segment-points"), seed});
    } else {
      throw UsageError("unknown mode '" + mode + "' (known: nominal, route)");
    }
    const railway::DisruptionParams disruptions{count("blocked-trains"), count("blocked-tracks"), count("slowdowns"),
                                                count("engine-failures")};
    const bool deadlock = vm.count("infeasible") != 0U && vm["infeasible"].as<std::string>() == "deadlock";
    const bool twin = vm.count("feasible-twin") != 0U;
    if (twin && !deadlock) throw UsageError("--feasible-twin needs --infeasible deadlock");
    if (deadlock) {
      if (mode != "route") throw UsageError("--infeasible deadlock needs --mode route");
      if (count("engine-failures") != 0) throw UsageError("--infeasible deadlock takes no engine failures (a rescue needs a depot origin)");
      railway::make_head_on(instance, twin);
    }
    railway::add_disruptions(instance, disruptions, seed + 500);
    if (deadlock) {
      require_feasible(instance);  // each train alone still reaches its goal: only meeting fails
      if (!twin) std::cerr << "infeasible by construction: t1 and t2 (broad gauge) meet head-on and every siding is meter only\n";
    } else if (vm.count("infeasible") != 0U) {
      const std::string how = vm["infeasible"].as<std::string>();
      if (how == "cut-route") {
        railway::make_infeasible(instance, railway::Infeasibility::kCutRoute, seed + 900);
      } else if (how == "wrong-gauge-rescue") {
        railway::make_infeasible(instance, railway::Infeasibility::kWrongGaugeRescue, seed + 900);
      } else {
        throw UsageError("unknown --infeasible '" + how + "' (known: cut-route, wrong-gauge-rescue, deadlock)");
      }
      const std::string why = railway::feasibility_problem(instance);
      if (why.empty()) throw std::logic_error("the instance made infeasible still passes the feasibility check");
      std::cerr << "infeasible by construction: " << why << "\n";
    } else {
      require_feasible(instance);
    }
  } catch (const std::invalid_argument& error) {
    throw UsageError(error.what());
  }
  if (vm.count("name") != 0U) instance.name = vm["name"].as<std::string>();
  const std::string text = railway::write_problem(instance);
  if (vm.count("out") != 0U) {
    write_file(vm["out"].as<std::string>(), text);
  } else {
    std::cout << text;
  }
  if (vm.count("stats") != 0U) std::cerr << stats_text(railway::instance_stats(instance));
  return ExitCode::kOk;
}

}  // namespace dartplan::cli
