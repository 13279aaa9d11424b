#pragma once

// The incremental solve loop: lengthen the horizon until the goal is satisfiable, then tighten
// the makespan bound until it is not, on one Z3 solver, with the horizon and each bound behind
// assumption literals so that learned clauses survive. Every plan found is validated as it will
// be printed before it counts.

#include <z3++.h>

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "dartplan/encodings/encoding.hpp"
#include "dartplan/ground/ground_task.hpp"
#include "dartplan/rational.hpp"
#include "dartplan/solve/timed_plan.hpp"

namespace dartplan::solve {

struct SolveOptions {
  std::string encoding = "parallel";
  Rational epsilon{1, 1000};
  double time_limit_seconds = 300;
  std::optional<std::size_t> memory_limit_mb;  // passed to Z3
  std::optional<std::size_t> horizon;          // solve this number of steps only
  std::size_t max_horizon = 100000;
  bool anytime = false;  // after optimal-for-horizon, try longer horizons while time remains
  // Run a quick sequential search before the solver (not with `horizon`): its plan is the answer
  // when it meets the lower bound, a fallback otherwise, and where the encoding can start from
  // a plan (causal) the solver's first model.
  bool search_first = true;
  std::string dump_smt2;  // if set: write the formula of the last check there, assumptions asserted
  std::size_t threads = 0;  // for independent parts: 0 = one per core
};

enum class MakespanStatus {
  kOptimal,            // equal to the admissible lower bound
  kOptimalForHorizon,  // no shorter makespan within the horizon
  kBestFound,          // the search stopped (time, memory, interrupt) before proving more
};
const char* to_string(MakespanStatus status);

enum class Outcome {
  kPlan,
  kUnsolvable,      // the relaxed reachability proves it
  kNoPlan,          // none found within the limits
  kRejectedPlan,    // a plan failed validation: a bug
};

struct SolveStats {
  std::size_t horizon = 0;         // steps of the encoding that gave the best plan; 0: the sequential search did
  std::size_t proven_horizon = 0;  // the largest horizon at which no shorter plan exists
  encodings::EncodingSize size;
  std::size_t checks = 0;
  double seconds = 0;
};

struct SolveResult {
  Outcome outcome = Outcome::kNoPlan;
  TimedPlan plan;
  MakespanStatus status = MakespanStatus::kBestFound;
  std::optional<std::int64_t> lower_bound;  // units
  std::string reason;                       // why the search stopped, or what validation said
  SolveStats stats;
};

// What the planner reports as it goes (the CLI prints it on stderr).
class SolveObserver {
 public:
  virtual ~SolveObserver() = default;
  virtual void on_start(std::optional<std::int64_t> /*lower_bound*/, std::size_t /*first_horizon*/) {}
  virtual void on_encoded(std::size_t /*horizon*/, const encodings::EncodingSize& /*size*/, double /*seconds*/) {}
  virtual void on_check(std::size_t /*horizon*/, std::optional<std::int64_t> /*bound*/, const std::string& /*result*/,
                        const encodings::EncodingSize& /*size*/, double /*seconds*/) {}
  virtual void on_plan(const TimedPlan& /*plan*/, std::size_t /*horizon*/) {}
  virtual void on_parts(std::size_t /*parts*/) {}
  virtual void on_part(std::size_t /*index*/, std::size_t /*parts*/, const struct SolveResult& /*result*/) {}
};

// Checks a plan as printed; returns an empty string if valid, else what is wrong.
using PlanChecker = std::function<std::string(const TimedPlan&)>;

class Planner {
 public:
  // `context`, when given, is shared with other planners (one per part of a task): creating a
  // Z3 context per part would cost more than solving the small ones.
  Planner(const ground::GroundTask& task, SolveOptions options, SolveObserver& observer, PlanChecker checker,
          std::shared_ptr<z3::context> context = nullptr);
  // A context configured for these options (Z3's global parameters are set first).
  static std::shared_ptr<z3::context> make_context(const SolveOptions& options);
  SolveResult solve();
  // Stops the search at the next opportunity; safe to call from a signal handler.
  void interrupt();

 private:
  SolveResult search();
  TimedPlan extract(const z3::model& model, const encodings::Encoding& encoding) const;
  double elapsed() const;
  bool out_of_time() const;
  // A check under the time limit, and under `at_most_seconds` if that is sooner.
  z3::check_result check(z3::solver& solver, const z3::expr_vector& assumptions, double at_most_seconds = 1e9);
  void dump(z3::solver& solver, const z3::expr_vector& assumptions) const;
  // A validated plan below the lower bound means the bound is wrong: throws std::logic_error.
  void check_against_bound(const TimedPlan& plan) const;
  // The sequential search's plan replaces the result where the solver has none or a longer one.
  void prefer_searched_plan();

  const ground::GroundTask& task_;
  SolveOptions options_;
  SolveObserver& observer_;
  PlanChecker checker_;
  std::shared_ptr<z3::context> context_;  // declared before everything that holds expressions
  std::atomic<bool> interrupted_{false};
  double started_ = 0;
  SolveResult result_;
  std::string last_unknown_;  // Z3's reason for the last `unknown`
  unsigned timeout_ms_ = 0;   // the per-check timeout the solver has
  std::optional<TimedPlan> searched_;  // the sequential search's plan, validated
};

}  // namespace dartplan::solve
