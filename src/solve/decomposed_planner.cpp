#include "dartplan/solve/decomposed_planner.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <mutex>
#include <thread>

namespace dartplan::solve {

namespace {

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::size_t cores() { return std::max<std::size_t>(1, std::thread::hardware_concurrency()); }

}  // namespace

DecomposedPlanner::DecomposedPlanner(const ground::GroundTask& task, SolveOptions options, SolveObserver& observer,
                                     PlanChecker checker)
    : task_(task), options_(std::move(options)), observer_(observer), checker_(std::move(checker)),
      current_(std::max(options_.threads, cores())) {}

void DecomposedPlanner::interrupt() {
  interrupted_ = true;
  if (Planner* planner = whole_.load()) planner->interrupt();
  for (std::atomic<Planner*>& worker : current_) {
    if (Planner* planner = worker.load()) planner->interrupt();
  }
}

SolveResult DecomposedPlanner::solve() {
  const double started = now_seconds();
  const std::vector<ground::TaskPart> parts =
      options_.horizon ? std::vector<ground::TaskPart>{} : ground::split_independent(task_);
  if (parts.empty()) return solve_whole();
  observer_.on_parts(parts.size());
  SolveResult whole = merge(parts, solve_parts(parts, started));
  whole.stats.seconds = now_seconds() - started;
  return whole;
}

SolveResult DecomposedPlanner::solve_whole() {
  Planner planner(task_, options_, observer_, checker_);
  whole_ = &planner;
  if (interrupted_) planner.interrupt();
  SolveResult result = planner.solve();
  whole_ = nullptr;
  return result;
}

// Parts are solved on as many threads as the machine has cores, each with its own Z3 context
// (contexts are not shared between threads), one part after another; each part's planner
// validates nothing (the whole plan is validated once) and reports to a quiet observer.
std::vector<SolveResult> DecomposedPlanner::solve_parts(const std::vector<ground::TaskPart>& parts, double started_at) {
  const std::size_t workers =
      std::min({parts.size(), current_.size(), options_.threads != 0 ? options_.threads : cores()});
  std::vector<SolveResult> results(parts.size());
  std::atomic<std::size_t> next{0};
  std::mutex report;
  std::exception_ptr failure;  // the first exception a worker met, rethrown after the join
  auto work = [&](std::size_t worker) {
    try {
      SolveObserver quiet;
      const PlanChecker none = [](const TimedPlan&) { return std::string(); };
      const auto context = std::make_shared<LazyContext>();
      for (std::size_t p = next++; p < parts.size(); p = next++) {
        SolveOptions options = options_;
        options.time_limit_seconds = std::max(0.001, options_.time_limit_seconds - (now_seconds() - started_at));
        options.dump_smt2.clear();
        Planner planner(parts[p].task, options, quiet, none, context);
        current_[worker] = &planner;
        if (interrupted_) planner.interrupt();
        results[p] = planner.solve();
        current_[worker] = nullptr;
        const std::lock_guard<std::mutex> lock(report);
        observer_.on_part(p, parts.size(), results[p]);
      }
    } catch (...) {
      current_[worker] = nullptr;
      {
        const std::lock_guard<std::mutex> lock(report);
        if (!failure) failure = std::current_exception();
      }
      interrupt();
    }
  };
  std::vector<std::thread> threads;
  for (std::size_t w = 1; w < workers; ++w) threads.emplace_back(work, w);
  work(0);
  for (std::thread& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
  return results;
}

SolveResult DecomposedPlanner::merge(const std::vector<ground::TaskPart>& parts, std::vector<SolveResult> results) const {
  SolveResult whole;
  whole.outcome = Outcome::kPlan;
  whole.status = MakespanStatus::kOptimal;
  whole.stop = StopReason::kMeetsLowerBound;
  whole.lower_bound = 0;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    SolveResult& part = results[p];
    if (part.outcome != Outcome::kPlan) {
      part.reason = "part " + std::to_string(p + 1) + " of " + std::to_string(parts.size()) + ": " + part.reason;
      part.plan = {};
      return part;
    }
    for (const TimedStep& step : part.plan.steps) {
      whole.plan.steps.push_back({parts[p].actions[step.action], step.start, step.duration});
    }
    whole.plan.makespan = std::max(whole.plan.makespan, part.plan.makespan);
    whole.lower_bound = std::max(*whole.lower_bound, part.lower_bound.value_or(0));
    whole.stats.horizon = std::max(whole.stats.horizon, part.stats.horizon);
    whole.stats.checks += part.stats.checks;
    whole.stats.size += part.stats.size;
  }
  // The makespan is set by the parts that reach it; its status is theirs, the weakest of them.
  for (const SolveResult& part : results) {
    if (part.plan.makespan != whole.plan.makespan) continue;
    if (part.status == MakespanStatus::kBestFound || whole.status == MakespanStatus::kBestFound) {
      whole.status = MakespanStatus::kBestFound;
      whole.stop = part.status == MakespanStatus::kBestFound ? part.stop : whole.stop;
    } else if (part.status == MakespanStatus::kOptimalForHorizon) {
      whole.status = MakespanStatus::kOptimalForHorizon;
      whole.stop = StopReason::kNoShorterAtHorizon;
      whole.stats.proven_horizon = std::max(whole.stats.proven_horizon, part.stats.proven_horizon);
    }
  }
  std::sort(whole.plan.steps.begin(), whole.plan.steps.end(), [&](const TimedStep& a, const TimedStep& b) {
    if (a.start != b.start) return a.start < b.start;
    return ground::action_name(task_, task_.action(a.action)) < ground::action_name(task_, task_.action(b.action));
  });
  if (const std::string problem = checker_(whole.plan); !problem.empty()) {
    whole.outcome = Outcome::kRejectedPlan;
    whole.stop = StopReason::kPlanRejected;
    whole.reason = problem;
    return whole;
  }
  observer_.on_plan(whole.plan, whole.stats.horizon, whole.stats.found_by);
  whole.reason = std::to_string(parts.size()) + " independent parts; " +
                 (whole.status == MakespanStatus::kOptimal ? "the longest equals its lower bound" : "see the longest part");
  return whole;
}

}  // namespace dartplan::solve
