#include <malloc.h>
#include <sys/resource.h>

#include <boost/program_options.hpp>
#include <chrono>
#include <fstream>
#include <fmt/format.h>
#include <iostream>
#include <memory>
#include <mutex>

#include "arguments.hpp"
#include "commands.hpp"
#include "dartplan/core/time_units.hpp"
#include "dartplan/encodings/registry.hpp"
#include "dartplan/ground/grounder.hpp"
#include "dartplan/ground/simplifier.hpp"
#include "dartplan/io/diagnostics.hpp"
#include "dartplan/io/logger.hpp"
#include "dartplan/pddl/errors.hpp"
#include "dartplan/pddl/parser.hpp"
#include "dartplan/solve/decomposed_planner.hpp"
#include "dartplan/solve/plan_validation.hpp"
#include "dartplan/solve/z3_parameters.hpp"
#include "plan_output.hpp"
#include "progress_log.hpp"
#include "watched_solve.hpp"

namespace po = boost::program_options;

namespace dartplan::cli {

namespace {

std::string encoding_help() {
  std::string text = "the SMT encoding, one of:";
  for (const encodings::EncodingInfo& info : encodings::registered_encodings()) {
    text += "\n  " + info.name + ": " + info.summary;
  }
  return text;
}

po::options_description solve_options() {
  const solve::SolveOptions defaults;
  po::options_description options("Options");
  options.add_options()("help,h", "show this help")(
      "time-limit", ranged<double>("time-limit", 0.001, 1e7)->default_value(300), "stop after this many seconds with the best plan found")(
      "memory-limit", ranged<std::size_t>("memory-limit", 1, std::size_t{1} << 22), "megabytes for Z3 (the process may use a little more)")(
      "horizon", ranged<std::size_t>("horizon", 1, 100000), "solve with exactly this many steps")(
      "epsilon", po::value<std::string>()->default_value("0.001"), "separation of interfering happenings")(
      "encoding", po::value<std::string>()->default_value(defaults.encoding), encoding_help().c_str())(
      "anytime", "print each better plan as it is found (IPC format after a '; improvement N' line, or with --json one JSON object per line; with --out, the file is replaced by each), then the final answer; the horizon loop also tries longer horizons while time remains")(
      "no-search", "skip the quick sequential search run before the solver (its plan is the answer when it meets the lower bound, a fallback otherwise, and the causal encoding starts from it; without it, or without its plan, the default encoding is causal)")(
      "search-share", po::value<double>()->default_value(defaults.search_share),
      "share of the time limit whose work the searches get (at least a quarter of the limit up to 5 s, at most 30 s), counted in states as the reference machine does 40 M units a second, so the same command gives the same search plans on any machine; the clock caps them at twice that share (on 8 loops x 8 trains they need about 5.4 s)")(
      "warm-start-max-assertions", ranged<std::size_t>("warm-start-max-assertions", 0, 1000000000)->default_value(defaults.warm_start_max_assertions),
      "no warm start from the search's plan above this formula size (propagating it took over a minute at 217 k assertions, 14 s at 94 k)")(
      "lns-share", po::value<double>()->default_value(defaults.lns_share),
      "share of the time left after the search for large-neighbourhood search, before the horizon loop (0: none; on 4 loops x 4 trains it took 546.6 to 415.5 in 40 s, where the horizon loop improved nothing); without --encoding, all of it where the loop's first horizon is predicted to take more than a quarter of the rest to encode (6 x 6 routes: 923 k assertions)")(
      "proof-probe-share", po::value<double>()->default_value(defaults.proof_probe_share),
      "without --encoding: share of the time left, before large-neighbourhood search or another encoding's horizon loop, for the whole task's first horizon in the causal encoding, which orders interchangeable objects and the holders of unary resources (0: none; where it decides, that is the answer: IPC match-cellar 1 in 0.4 s, where the neighbourhoods took the whole minute)")(
      "bound-probe-share", po::value<double>()->default_value(defaults.bound_probe_share),
      "share of the time limit for the first check, at the lower bound (where the bound is loose, routes, proving so can cost more than finding a plan)")(
      "z3-param", po::value<std::vector<std::string>>()->composing(), "NAME=VALUE set on every Z3 solver (for experiments; repeatable)")(
      "dump-smt2", po::value<std::string>(), "write the formula of the last check to FILE (z3 FILE reads it)")(
      "json", "print the plan, makespan, status and statistics as JSON")(
      "out", po::value<std::string>(), "write the plan to FILE instead of stdout")(
      "proof", po::value<std::string>(), "with an unsolvable answer, write the certificate it rests on to FILE (`dartplan check-proof DOMAIN PROBLEM FILE` re-checks it)")(
      "no-validate", "do not validate plans before printing them")("quiet,q", "no progress on stderr");
  return options;
}

void limit_memory(std::size_t mb) {
  // The limit is on address space, where glibc's malloc reserves 64 MB for each thread's arena
  // beyond the main one (an 8 x 8 route's run: 401 MB reserved, 20 MB used), so that a
  // search's second thread, not the task, ran out. An arena for each of the planner's threads
  // (at most six at once), their reservations added to the limit: one for all made the weave
  // 54% slower (the paper suite's p83: 35 s for its first 77 trains, 23 s with glibc's default
  // of 16, 27 s with 4, 25 s with 8; its threads waiting on malloc's lock).
  constexpr int kArenas = 8;
  constexpr std::size_t kArenaReservationMb = 64;
  mallopt(M_ARENA_MAX, kArenas);
  // The process limit leaves room above Z3's own for the task and the address space overhead.
  const rlim_t bytes = static_cast<rlim_t>(mb + 256 + (kArenas - 1) * kArenaReservationMb) * 1024 * 1024;
  const rlimit limit{bytes, bytes};
  setrlimit(RLIMIT_AS, &limit);
}

double share(const po::variables_map& vm, const char* name) {
  const double value = vm[name].as<double>();
  if (!(value > 0 && value <= 1)) throw UsageError(std::string("--") + name + " must be in (0, 1]");
  return value;
}

solve::SolveOptions read_options(const po::variables_map& vm) {
  solve::SolveOptions options;
  options.time_limit_seconds = vm["time-limit"].as<double>();
  if (!(options.time_limit_seconds > 0)) throw UsageError("--time-limit must be positive");
  const auto epsilon = Rational::parse_decimal(vm["epsilon"].as<std::string>());
  if (!epsilon || *epsilon <= Rational(0)) throw UsageError("--epsilon must be a positive decimal number");
  // Plans are timed in whole units: a finer ε would be rounded up, silently.
  if (!to_units(*epsilon, Rounding::kUp) || to_units(*epsilon, Rounding::kUp) != to_units(*epsilon, Rounding::kDown)) {
    throw UsageError("--epsilon must be a multiple of 0.001 (the time unit of plans), not " + vm["epsilon"].as<std::string>());
  }
  options.epsilon = *epsilon;
  options.encoding = vm["encoding"].as<std::string>();
  options.planner_picks_encoding = vm["encoding"].defaulted();
  if (encodings::find_encoding(options.encoding) == nullptr) {
    throw UsageError("unknown encoding '" + options.encoding + "' (known: " + fmt::format("{}", fmt::join(encodings::encoding_names(), ", ")) + ")");
  }
  options.anytime = vm.count("anytime") != 0U;
  options.unsolvability_certificate = vm.count("proof") != 0U;
  options.search_first = vm.count("no-search") == 0U;
  options.search_share = share(vm, "search-share");
  options.bound_probe_share = share(vm, "bound-probe-share");
  options.lns_share = vm["lns-share"].as<double>();
  options.proof_probe_share = vm["proof-probe-share"].as<double>();
  if (!(options.proof_probe_share >= 0 && options.proof_probe_share <= 1)) {
    throw UsageError("--proof-probe-share must be in [0, 1]");
  }
  if (!(options.lns_share >= 0 && options.lns_share <= 1)) throw UsageError("--lns-share must be in [0, 1]");
  options.warm_start_max_assertions = vm["warm-start-max-assertions"].as<std::size_t>();
  if (vm.count("horizon") != 0U) {
    options.horizon = vm["horizon"].as<std::size_t>();
    if (*options.horizon == 0) throw UsageError("--horizon must be at least 1");
  }
  if (vm.count("z3-param") != 0U) {
    for (const std::string& param : vm["z3-param"].as<std::vector<std::string>>()) {
      const auto eq = param.find('=');
      if (eq == std::string::npos || eq == 0) throw UsageError("--z3-param takes NAME=VALUE, not '" + param + "'");
      const std::string name = param.substr(0, eq);
      const std::string value = param.substr(eq + 1);
      const std::string problem = solve::z3_parameter_problem(name, value);
      if (!problem.empty()) throw UsageError("--z3-param " + param + ": " + problem);
      options.z3_params.emplace_back(name, value);
    }
  }
  if (vm.count("dump-smt2") != 0U) options.dump_smt2 = vm["dump-smt2"].as<std::string>();
  if (vm.count("memory-limit") != 0U) {
    const std::size_t mb = vm["memory-limit"].as<std::size_t>();
    if (mb == 0) throw UsageError("--memory-limit must be positive");
    options.memory_limit_mb = mb;
  }
  return options;
}

// What the planner's thread reads from the command line to load the task.
struct TaskFiles {
  std::string domain;
  std::string problem;
  std::string epsilon;  // as given, checked by read_options
};

// Everything the planner's thread uses, on the heap and shared with that thread: if the thread
// is abandoned at the hard deadline, it runs on with all of it until the process leaves. The
// thread also parses and grounds (load()), so that the time limit holds there too.
struct SolveJob {
  SolveJob(io::Logger& logger, std::optional<std::string> proof) : log(logger), progress(logger), proof_path(std::move(proof)) {}
  void load(const TaskFiles& files) {
    domain = pddl::parse_domain_file(files.domain);
    problem = pddl::parse_problem_file(domain, files.problem);
    ground::GroundingStats grounding;
    ground::GroundTask grounded = ground::ground(domain, problem, &grounding);
    log.info(fmt::format("grounded: {} atoms, {} actions, {} happenings", grounded.atoms.size(), grounded.actions.size(),
                         grounded.happenings.size()));
    ground::SimplifyStats simplified;
    const Rational epsilon = *Rational::parse_decimal(files.epsilon);
    task = ground::simplify(std::move(grounded), &simplified, to_units(epsilon, Rounding::kUp).value_or(1));
    log.info(fmt::format("simplified: {} atoms, {} actions ({} impossible, {} irrelevant removed{}), {} happenings",
                         task.atoms.size(), task.actions.size(), simplified.actions_impossible,
                         simplified.actions_irrelevant,
                         simplified.actions_too_short == 0
                             ? std::string()
                             : fmt::format(", {} shorter than epsilon with interfering start and end",
                                           simplified.actions_too_short),
                         task.happenings.size()));
  }
  void make_planner(solve::SolveOptions options, bool validate) {
    solve::PlanChecker checker = validate ? solve::validating_checker(domain, problem, task, options.epsilon)
                                          : solve::PlanChecker([](const solve::TimedPlan&) { return std::string(); });
    const std::lock_guard<std::mutex> lock(interrupting);
    planner.emplace(task, std::move(options), progress, std::move(checker));
    if (interrupted) planner->interrupt();  // a signal while the task was loading
  }
  // From the watching thread: SIGINT or SIGTERM, before or after the planner exists.
  void interrupt() {
    const std::lock_guard<std::mutex> lock(interrupting);
    interrupted = true;
    if (planner) planner->interrupt();
  }
  io::Logger& log;
  pddl::Domain domain;
  pddl::Problem problem;
  ground::GroundTask task;
  ProgressLog progress;
  std::optional<std::string> proof_path;  // --proof
  std::optional<solve::DecomposedPlanner> planner;
  std::mutex interrupting;  // guards `planner`'s creation against interrupt()
  bool interrupted = false;
};

std::string status_text(const solve::SolveResult& result) {
  std::string status = solve::to_string(result.status);
  if (result.status == solve::MakespanStatus::kOptimalForHorizon) status += " " + std::to_string(result.stats.proven_horizon);
  return status;
}

// The certificate of an unsolvable answer, where its proof has one; said on stderr either way.
void write_certificate(const std::string& path, const solve::SolveResult& result) {
  if (result.certificate.empty()) {
    std::cerr << "no certificate written: the proof (temporal relaxation or h2) has none, and no projection proved the same in time\n";
    return;
  }
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file << result.certificate;
  file.close();
  if (!file) throw pddl::FileError(path, "cannot write the certificate");
  std::cerr << "certificate written to " << path << " (dartplan check-proof re-checks it)\n";
}

// The best plan reported before a failure or a hard stop, printed as the answer; `why` goes
// to stderr.
ExitCode print_best(const SolveJob& job, const PlanOutput& output, const std::string& why) {
  const std::optional<solve::SolveResult> best = job.progress.best();
  if (!best) {
    output.write_abandoned(why);  // --json answers with an object even so
    std::cerr << "no plan: " << why << "\n";
    return ExitCode::kNoPlanInLimits;
  }
  output.write(job.task, *best);
  std::cerr << "makespan " << units_text(best->plan.makespan) << " (best found): " << why
            << " (the last plan reported is printed)\n";
  return ExitCode::kOk;
}

ExitCode report(const SolveJob& job, const PlanOutput& output, const solve::SolveResult& result, io::Logger& log) {
  switch (result.outcome) {
    case solve::Outcome::kUnsolvable:
      output.write_no_plan(job.task, result);
      std::cerr << "unsolvable: " << result.reason << "\n";
      if (result.proof && result.proof->missing && !result.proof->missing->facts.empty()) {
        std::cerr << "cause: " << missing_facts_text(*result.proof->missing) << "\n";
      }
      if (job.proof_path) write_certificate(*job.proof_path, result);
      return ExitCode::kUnsolvable;
    case solve::Outcome::kNoPlan:
      output.write_no_plan(job.task, result);
      std::cerr << "no plan: " << result.reason << "\n";
      return ExitCode::kNoPlanInLimits;
    case solve::Outcome::kRejectedPlan:
      std::cerr << "dartplan: internal error: a plan the planner found is invalid; not printing it.\n"
                << result.reason << "\n";
      return ExitCode::kPlanRejected;
    case solve::Outcome::kPlan: break;
  }
  output.write(job.task, result);
  log.info(fmt::format("makespan {} ({}; lower bound {}), {} actions, {}, {} checks; {}", units_text(result.plan.makespan),
                       status_text(result), result.lower_bound ? units_text(*result.lower_bound) : "none",
                       result.plan.steps.size(), steps_text(result.stats.horizon, result.stats.found_by), result.stats.checks, result.reason));
  return ExitCode::kOk;
}

// A failure of the planner's thread: with a plan reported before it, that plan is the answer;
// without, the failure is the answer (an unsupported construct is an input error).
ExitCode report_failure(const SolveJob& job, const PlanOutput& output, std::exception_ptr failure,
                        const std::string& problem_path) {
  try {
    std::rethrow_exception(failure);
  } catch (const encodings::UnsupportedTask& error) {
    if (!job.progress.best()) throw pddl::UnsupportedFeature(problem_path, error.what());
    return print_best(job, output, std::string("the solver refused the task: ") + error.what());
  } catch (const std::bad_alloc&) {
    if (!job.progress.best()) throw;
    return print_best(job, output, "out of memory");
  } catch (const std::exception& error) {
    if (!job.progress.best()) throw;
    std::cerr << "dartplan: internal error: " << error.what() << "\n";
    return print_best(job, output, "internal error after a validated plan");
  }
}

}  // namespace

ExitCode run_solve(const std::vector<std::string>& args) {
  const auto started = std::chrono::steady_clock::now();
  const auto parsed = parse_command_line(
      args, solve_options(),
      {"solve", "DOMAIN PROBLEM [OPTIONS]",
       "Finds a temporal plan, validates it and prints it in IPC format; progress goes to stderr.\n"
       "Exit codes: 0 plan found, 1 input error, 2 usage, 3 proven unsolvable, 4 no plan within\n"
       "the limits, 5 a plan failed validation (a bug in dartplan), 70 internal error.",
       {"domain", "problem"}});
  if (!parsed) return ExitCode::kOk;
  const po::variables_map& vm = *parsed;
  solve::SolveOptions options = read_options(vm);
  if (options.memory_limit_mb) limit_memory(*options.memory_limit_mb);
  // Shared with the planner's thread (it streams improvements), which may outlive this call.
  const auto shared_output = std::make_shared<const PlanOutput>(
      vm.count("json") != 0U, vm.count("out") != 0U ? std::optional(vm["out"].as<std::string>()) : std::nullopt,
      options.anytime);
  const PlanOutput& output = *shared_output;
  // Blocked from here on, in this thread and every thread it starts: SIGINT and SIGTERM only
  // reach the watch below.
  SignalGuard signals;
  io::Logger log(std::cerr, vm.count("quiet") != 0U ? io::Logger::Level::kQuiet : io::Logger::Level::kInfo);
  // The time limit is the whole process's: parsing and grounding count (on the planner's thread,
  // watched: a 101 k-action task took 7.7 s to load under a 2 s limit before they were), and a
  // margin is kept for printing. The planner stops a margin early; the watch gives up on it half
  // a margin before the limit.
  const double limit = options.time_limit_seconds;
  const double margin = std::min(1.0, 0.05 * limit);
  const auto job = std::make_shared<SolveJob>(log, vm.count("proof") != 0U ? std::optional(vm["proof"].as<std::string>()) : std::nullopt);
  const TaskFiles files{vm["domain"].as<std::string>(), vm["problem"].as<std::string>(), vm["epsilon"].as<std::string>()};
  const bool validate = vm.count("no-validate") == 0U;
  if (options.anytime) {
    job->progress.on_improvement([shared_output, task = &job->task](const solve::TimedPlan& plan,
                                                                    const std::string& found_by, double seconds) {
      shared_output->write_improvement(*task, plan, found_by, seconds);
    });
  }
  const auto hard_deadline = started + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                           std::chrono::duration<double>(limit - margin / 2));
  const Watched watched = run_watched(
      [job, files, options, validate, started, limit, margin]() mutable {
        job->load(files);
        const double remaining = limit - std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        options.time_limit_seconds = std::max(0.001, remaining - margin);
        job->make_planner(options, validate);
        return job->planner->solve();
      },
      [job] { job->interrupt(); }, hard_deadline, signals);
  if (watched.abandoned) throw LeaveNow(print_best(*job, output, "time limit (the solver was still busy)"));
  if (watched.failure) return report_failure(*job, output, watched.failure, vm["problem"].as<std::string>());
  return report(*job, output, *watched.result, log);
}

}  // namespace dartplan::cli
