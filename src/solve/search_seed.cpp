#include "search_seed.hpp"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include "dartplan/core/thread_priority.hpp"
#include "dartplan/solve/sequential_search.hpp"

namespace dartplan::solve {

double search_seconds(const SolveOptions& options) {
  constexpr double kShortLimitShare = 0.25;
  constexpr double kShortLimitSeconds = 5;
  constexpr double kMaxSeconds = 30;
  const double limit = options.time_limit_seconds;
  return std::min(kMaxSeconds, std::max(limit * options.search_share, std::min(limit * kShortLimitShare, kShortLimitSeconds)));
}

const char* to_string(SeedSource source) {
  switch (source) {
    case SeedSource::kSequential: return "sequential search";
    case SeedSource::kInterleaved: return "interleaving search";
    case SeedSource::kNeighbourhoodRepair: return "large-neighbourhood search (repair)";
    case SeedSource::kNeighbourhoodSolver: return "large-neighbourhood search (Z3)";
  }
  return "search";
}

namespace {

// Runs `job` on its own thread and then `done`; join() hands back what the job threw.
class SearchThread {
 public:
  SearchThread(std::function<void()> job, std::function<void()> done)
      : thread_([this, job = std::move(job), done = std::move(done)] {
          try {
            job();
          } catch (...) {
            error_ = std::current_exception();
          }
          done();
        }) {}
  SearchThread(const SearchThread&) = delete;
  SearchThread& operator=(const SearchThread&) = delete;
  ~SearchThread() {
    if (thread_.joinable()) thread_.join();
  }
  void join() {
    thread_.join();
    if (error_) std::rethrow_exception(error_);
  }

 private:
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace

bool search_seeds(const ground::GroundTask& task, const SolveOptions& options, std::int64_t epsilon_units,
                  double seconds_left, const std::atomic<bool>& interrupted,
                  const std::function<bool(SeedSource, TimedPlan)>& take) {
  // The work the searches' share of the limit buys on the reference machine; the clock caps
  // them at twice that share, so a machine up to twice as slow gets the same plans.
  constexpr double kWorkPerSecond = 40e6;
  const double seconds = search_seconds(options);
  // Both searches run at once, each on a core: on a large network the sequential search spends
  // its whole cap without a plan (the paper suite's L instances, 16 loops x 64 trains) and the
  // interleaving search is the way to one, its first order taking 10-40 s; where the sequential
  // search's plan meets the bound (the published instances), the weave stops with it.
  // They stop when `take` has had a plan good enough or the planner is interrupted.
  std::atomic<bool> stop{false};
  std::mutex taking;
  auto offer = [&](SeedSource source, TimedPlan plan) {
    const std::lock_guard<std::mutex> lock(taking);
    if (stop) return false;
    if (!take(source, std::move(plan))) stop = true;
    return !stop;
  };
  bool sequential_cut = false;
  const SequentialSearchLimits sequential{std::min(seconds_left, 2 * seconds), options.search_max_states, &stop,
                                          static_cast<std::uint64_t>(seconds * kWorkPerSecond), &sequential_cut, epsilon_units};
  // The weave may take most of the limit for a first plan (on the paper suite's largest
  // instances its first order takes longer than half of it, and no formula gets a plan there
  // in the time left), then tries further orders up to half the limit; each better order's
  // plan is offered at once. Its first plan must leave a tenth of the limit (at least 2 s, at
  // most half the time left) for validating it and ending: on the paper suite's VL3 (107
  // trains, 27 k actions) validating the plan takes 1.9 s, the step after the search 2 s more.
  constexpr double kWeaveFirstPlanShare = 0.85;
  constexpr double kWeaveShare = 0.5;
  constexpr double kEndingShare = 0.1;
  constexpr double kEndingSeconds = 2;
  bool weave_cut = false;
  SequentialSearchLimits weave = sequential;
  const double improve_seconds = std::min(seconds_left, std::max(weave.seconds, kWeaveShare * options.time_limit_seconds));
  const double ending = std::min(std::max(kEndingShare * options.time_limit_seconds, kEndingSeconds), 0.5 * seconds_left);
  weave.seconds = std::min(std::max(improve_seconds, kWeaveFirstPlanShare * options.time_limit_seconds), seconds_left - ending);
  // The last trains of a first plan, placed after everything, may take half of that (p91: the
  // pace misjudged the last 2 of 107, and the order had no plan).
  weave.grace_seconds = ending / 2;
  weave.cut_short = &weave_cut;
  // The planner's interrupt (a signal, the limit, a proof) reaches the searches through `stop`,
  // looked at while waiting for them to finish (a task of many independent parts runs this for
  // each part: the wait ends as soon as both have).
  std::mutex finishing;
  std::condition_variable finished;
  int running = 2;
  // A search that fails does not stop the other: out of memory in the weave's large timeline,
  // the sequential search may still get its plan (the failure is rethrown after it, and the
  // planner keeps that plan: faults_test.sh, memory limit after a plan).
  auto done = [&] {
    {
      const std::lock_guard<std::mutex> lock(finishing);
      --running;
    }
    finished.notify_all();
  };
  SearchThread sequential_search(
      [&] {
        // Where the interleaving search needs both cores (its solo plans, its later starts),
        // the sequential search, which on large networks finds no plan within its cap, yields
        // them: it runs where a core would idle.
        lower_this_thread_priority();
        if (const std::optional<SequentialPlan> sequence = find_sequential_plan(task, sequential)) {
          offer(SeedSource::kSequential, earliest_schedule(task, *sequence, epsilon_units));
        }
      },
      done);
  SearchThread woven_search(
      [&] {
        (void)find_interleaved_plan(
            task, epsilon_units, weave, [&](const TimedPlan& plan) { return offer(SeedSource::kInterleaved, plan); },
            improve_seconds);
      },
      done);
  {
    constexpr auto kPoll = std::chrono::milliseconds(10);
    std::unique_lock<std::mutex> lock(finishing);
    while (running > 0) {
      if (interrupted) stop = true;
      finished.wait_for(lock, kPoll);
    }
  }
  sequential_search.join();
  woven_search.join();
  return sequential_cut || weave_cut;
}

}  // namespace dartplan::solve
