#include <sys/resource.h>

#include <atomic>
#include <chrono>
#include <boost/program_options.hpp>
#include <csignal>
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>

#include "arguments.hpp"
#include "dartplan/alarm.hpp"
#include "commands.hpp"
#include "dartplan/ground/grounder.hpp"
#include "dartplan/io/diagnostics.hpp"
#include "dartplan/ground/simplifier.hpp"
#include "dartplan/io/logger.hpp"
#include "dartplan/pddl/errors.hpp"
#include "dartplan/pddl/parser.hpp"
#include "dartplan/solve/decomposed_planner.hpp"
#include "dartplan/solve/plan_validation.hpp"
#include "dartplan/solve/planner.hpp"

namespace po = boost::program_options;

namespace dartplan::cli {

namespace {

// Horizon 0: the plan came from the sequential search, not from an encoding's steps.
std::string steps_text(std::size_t horizon) {
  return horizon == 0 ? std::string("by sequential search") : fmt::format("{} steps", horizon);
}

// The planner a SIGINT interrupts. A signal handler can reach nothing else.
std::atomic<solve::DecomposedPlanner*> interrupt_target{nullptr};

void on_interrupt(int /*signal*/) {
  if (solve::DecomposedPlanner* planner = interrupt_target.load()) planner->interrupt();
}

class ProgressLog : public solve::SolveObserver {
 public:
  explicit ProgressLog(io::Logger& log) : log_(log) {}
  // The shortest plan reported (validated, of the whole task: parts report to a quiet observer).
  std::optional<solve::SolveResult> best() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    std::optional<solve::SolveResult> out = best_;
    if (out) out->lower_bound = lower_bound_;  // the search's plan comes before the bound is reported
    return out;
  }
  void on_start(std::optional<std::int64_t> lower_bound, std::size_t first_horizon) override {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      lower_bound_ = lower_bound;
    }
    log_.info(fmt::format("makespan lower bound {}, first horizon {}",
                          lower_bound ? solve::units_text(*lower_bound) : "none", first_horizon));
  }
  void on_encoded(std::size_t horizon, const encodings::EncodingSize& size, double /*seconds*/) override {
    log_.info(fmt::format("horizon {} encoded: {} occurrences, {} bool + {} int variables, {} assertions", horizon,
                          size.occurrences, size.bool_vars, size.int_vars, size.assertions));
  }
  void on_check(std::size_t horizon, std::optional<std::int64_t> bound, const std::string& result,
                const encodings::EncodingSize& /*size*/, double /*seconds*/) override {
    log_.info(fmt::format("horizon {}{}: {}", horizon, bound ? ", makespan <= " + solve::units_text(*bound) : "", result));
  }
  void on_parts(std::size_t parts) override { log_.info(fmt::format("the task splits into {} independent parts", parts)); }
  void on_part(std::size_t index, std::size_t parts, const solve::SolveResult& result) override {
    log_.info(fmt::format("part {}/{}: makespan {} ({}), {} actions, {}, {} checks", index + 1, parts,
                          solve::units_text(result.plan.makespan), solve::to_string(result.status),
                          result.plan.steps.size(), steps_text(result.stats.horizon), result.stats.checks));
  }
  void on_plan(const solve::TimedPlan& plan, std::size_t horizon) override {
    log_.info(fmt::format("plan with makespan {} ({} actions, {}), validated", solve::units_text(plan.makespan),
                          plan.steps.size(), steps_text(horizon)));
    const std::lock_guard<std::mutex> lock(mutex_);
    // The sequential search's plan comes first and the solver's first one may be longer.
    if (best_ && best_->plan.makespan <= plan.makespan) return;
    best_ = solve::SolveResult{};
    best_->outcome = solve::Outcome::kPlan;
    best_->plan = plan;
    best_->stats.horizon = horizon;
    best_->reason = "time limit (the solver was still busy; the last plan reported is printed)";
  }

 private:
  io::Logger& log_;
  mutable std::mutex mutex_;
  std::optional<std::int64_t> lower_bound_;
  std::optional<solve::SolveResult> best_;
};

nlohmann::json to_json(const ground::GroundTask& task, const solve::SolveResult& result) {
  nlohmann::json plan = nlohmann::json::array();
  for (const solve::TimedStep& step : result.plan.steps) {
    nlohmann::json s{{"time", solve::units_text(step.start)}, {"action", ground::action_name(task, task.action(step.action))}};
    if (task.action(step.action).durative) s["duration"] = solve::units_text(step.duration);
    plan.push_back(std::move(s));
  }
  return {{"plan", plan},
          {"makespan", solve::units_text(result.plan.makespan)},
          {"status", solve::to_string(result.status)},
          {"lower_bound", result.lower_bound ? nlohmann::json(solve::units_text(*result.lower_bound)) : nlohmann::json()},
          {"horizon", result.stats.horizon},
          {"proven_horizon", result.stats.proven_horizon},
          {"reason", result.reason},
          {"stats",
           {{"seconds", result.stats.seconds},
            {"checks", result.stats.checks},
            {"occurrences", result.stats.size.occurrences},
            {"bool_vars", result.stats.size.bool_vars},
            {"int_vars", result.stats.size.int_vars},
            {"assertions", result.stats.size.assertions}}}};
}

}  // namespace

ExitCode run_solve(const std::vector<std::string>& args) {
  const auto started = std::chrono::steady_clock::now();
  po::options_description options("Options");
  options.add_options()("help,h", "show this help")(
      "time-limit", po::value<double>()->default_value(300), "stop after this many seconds with the best plan found")(
      "memory-limit", po::value<std::size_t>(), "megabytes for Z3 (the process may use a little more)")(
      "horizon", po::value<std::size_t>(), "solve with exactly this many steps")(
      "epsilon", po::value<std::string>()->default_value("0.001"), "separation of interfering happenings")(
      "encoding", po::value<std::string>()->default_value("parallel"), "parallel, sequential or causal")(
      "anytime", "after the best makespan for a horizon, try longer horizons while time remains")(
      "no-search", "skip the quick sequential search run before the solver (its plan is the answer when it meets the lower bound, a fallback otherwise, and the causal encoding starts from it)")(
      "dump-smt2", po::value<std::string>(), "write the formula of the last check to FILE (z3 FILE reads it)")(
      "json", "print the plan, makespan, status and statistics as JSON")(
      "out", po::value<std::string>(), "write the plan to FILE instead of stdout")(
      "no-validate", "do not validate plans before printing them")("quiet,q", "no progress on stderr");
  const auto parsed = parse_command_line(
      args, options,
      {"solve", "DOMAIN PROBLEM [OPTIONS]",
       "Finds a temporal plan, validates it and prints it in IPC format; progress goes to stderr.\n"
       "Exit codes: 0 plan found, 1 input error, 2 usage, 3 proven unsolvable, 4 no plan within\n"
       "the limits, 5 a plan failed validation (a bug in dartplan).",
       {"domain", "problem"}});
  if (!parsed) return ExitCode::kOk;
  const po::variables_map& vm = *parsed;

  solve::SolveOptions solve_options;
  solve_options.time_limit_seconds = vm["time-limit"].as<double>();
  if (solve_options.time_limit_seconds <= 0) throw UsageError("--time-limit must be positive");
  const auto epsilon = Rational::parse_decimal(vm["epsilon"].as<std::string>());
  if (!epsilon || *epsilon <= Rational(0)) throw UsageError("--epsilon must be a positive decimal number");
  solve_options.epsilon = *epsilon;
  solve_options.encoding = vm["encoding"].as<std::string>();
  const std::vector<std::string> names = encodings::encoding_names();
  if (std::find(names.begin(), names.end(), solve_options.encoding) == names.end()) {
    std::string known;
    for (const std::string& name : names) known += (known.empty() ? "" : ", ") + name;
    throw UsageError("unknown encoding '" + solve_options.encoding + "' (known: " + known + ")");
  }
  solve_options.anytime = vm.count("anytime") != 0U;
  solve_options.search_first = vm.count("no-search") == 0U;
  if (vm.count("horizon") != 0U) {
    solve_options.horizon = vm["horizon"].as<std::size_t>();
    if (*solve_options.horizon == 0) throw UsageError("--horizon must be at least 1");
  }
  if (vm.count("dump-smt2") != 0U) solve_options.dump_smt2 = vm["dump-smt2"].as<std::string>();
  if (vm.count("memory-limit") != 0U) {
    const std::size_t mb = vm["memory-limit"].as<std::size_t>();
    if (mb == 0) throw UsageError("--memory-limit must be positive");
    solve_options.memory_limit_mb = mb;
    // The process limit leaves room above Z3's own for the task and the address space overhead.
    const rlim_t bytes = static_cast<rlim_t>(mb + 256) * 1024 * 1024;
    const rlimit limit{bytes, bytes};
    setrlimit(RLIMIT_AS, &limit);
  }

  io::Logger log(std::cerr, vm.count("quiet") != 0U ? io::Logger::Level::kQuiet : io::Logger::Level::kInfo);
  const pddl::Domain domain = pddl::parse_domain_file(vm["domain"].as<std::string>());
  const pddl::Problem problem = pddl::parse_problem_file(domain, vm["problem"].as<std::string>());
  ground::GroundingStats grounding;
  const ground::GroundTask grounded = ground::ground(domain, problem, &grounding);
  log.info(fmt::format("grounded: {} atoms, {} actions, {} happenings", grounded.atoms.size(), grounded.actions.size(),
                       grounded.happenings.size()));
  ground::SimplifyStats simplified;
  const ground::GroundTask task = ground::simplify(grounded, &simplified);
  log.info(fmt::format("simplified: {} atoms, {} actions ({} impossible, {} irrelevant removed), {} happenings",
                       task.atoms.size(), task.actions.size(), simplified.actions_impossible,
                       simplified.actions_irrelevant, task.happenings.size()));

  ProgressLog progress(log);
  solve::PlanChecker checker = vm.count("no-validate") != 0U
                                   ? solve::PlanChecker([](const solve::TimedPlan&) { return std::string(); })
                                   : solve::validating_checker(domain, problem, task, solve_options.epsilon);
  solve::DecomposedPlanner planner(task, solve_options, progress, checker);
  const auto write_plan = [&](const solve::SolveResult& result) {
    const std::string text = vm.count("json") != 0U ? to_json(task, result).dump(2) + "\n" : solve::plan_text(task, result.plan);
    if (vm.count("out") != 0U) {
      std::ofstream out(vm["out"].as<std::string>());
      out << text;
      if (!out) throw pddl::FileError(vm["out"].as<std::string>(), "cannot write the plan");
    } else {
      std::cout << text << std::flush;
    }
  };
  // The time limit is the whole process's: parsing and grounding count, and a margin is kept
  // for printing. Z3 4.8's simplex solver sometimes ignores both its timeout and an interrupt
  // on large formulas; then, just before the limit, print the last plan reported (or none) and
  // leave.
  const double limit = solve_options.time_limit_seconds;
  const double margin = std::min(1.0, 0.05 * limit);
  const double remaining = limit - std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  solve_options.time_limit_seconds = std::max(0.001, remaining - margin);
  const auto hard_stop = [&] {
    const std::optional<solve::SolveResult> best = progress.best();
    if (!best) {
      std::cerr << "no plan: time limit (the solver was still busy)\n" << std::flush;
      std::_Exit(static_cast<int>(ExitCode::kNoPlanInLimits));
    }
    try {
      write_plan(*best);
    } catch (const pddl::FileError& error) {
      std::cerr << io::format_diagnostic(error) << std::flush;
      std::_Exit(static_cast<int>(ExitCode::kInputError));
    }
    std::cerr << "makespan " << solve::units_text(best->plan.makespan) << " (best found): " << best->reason << "\n"
              << std::flush;
    std::_Exit(static_cast<int>(ExitCode::kOk));
  };
  std::optional<Alarm> hard_limit;
  hard_limit.emplace(std::max(0.001, remaining - margin / 2), hard_stop);
  interrupt_target = &planner;
  const auto previous = std::signal(SIGINT, on_interrupt);
  solve::SolveResult result;
  try {
    result = planner.solve();
  } catch (const encodings::UnsupportedTask& error) {
    hard_limit.reset();
    interrupt_target = nullptr;
    std::signal(SIGINT, previous);
    throw pddl::UnsupportedFeature(vm["problem"].as<std::string>(), error.what());
  }
  hard_limit.reset();
  interrupt_target = nullptr;
  std::signal(SIGINT, previous);

  switch (result.outcome) {
    case solve::Outcome::kUnsolvable:
      std::cerr << "unsolvable: " << result.reason << "\n";
      return ExitCode::kUnsolvable;
    case solve::Outcome::kNoPlan:
      std::cerr << "no plan: " << result.reason << "\n";
      return ExitCode::kNoPlanInLimits;
    case solve::Outcome::kRejectedPlan:
      std::cerr << "dartplan: internal error: a plan the planner found is invalid; not printing it.\n"
                << result.reason << "\n";
      return ExitCode::kPlanRejected;
    case solve::Outcome::kPlan: break;
  }
  write_plan(result);
  std::string status = solve::to_string(result.status);
  if (result.status == solve::MakespanStatus::kOptimalForHorizon) status += " " + std::to_string(result.stats.proven_horizon);
  log.info(fmt::format("makespan {} ({}; lower bound {}), {} actions, {}, {} checks; {}",
                       solve::units_text(result.plan.makespan), status,
                       result.lower_bound ? solve::units_text(*result.lower_bound) : "none", result.plan.steps.size(),
                       steps_text(result.stats.horizon), result.stats.checks, result.reason));
  return ExitCode::kOk;
}

}  // namespace dartplan::cli
