#pragma once

// One Z3 solver and the checks made on it: each under the time limit (Z3's timeout is per
// check), counted, with Z3's reason kept when it answers `unknown`, and optionally the formula
// of the last check dumped. Its parameters (the arithmetic solver, the user's `--z3-param`s)
// are set here, per solver. Z3 4.8 can drop assertions when a check is cut short by its
// timeout or an interrupt (seen: 121929 assertions, then 33052 after a timed-out check, and the
// next check's model started an action that never ended): after such a check the solver is
// rebuilt from the assertions it held before, so no later answer is about a weaker formula.

#include <z3++.h>

#include <cstddef>
#include <optional>
#include <string>

#include "../deadline.hpp"
#include "dartplan/solve/solve_options.hpp"

namespace dartplan::solve {

class SolverSession {
 public:
  // `checks` counts the checks made (the result's statistics).
  SolverSession(z3::context& context, const SolveOptions& options, const Deadline& deadline, std::size_t& checks);

  z3::solver& solver() { return solver_; }
  z3::context& context() { return context_; }
  // A check under the time limit, and under `at_most_seconds` if that is sooner.
  z3::check_result check(const z3::expr_vector& assumptions, double at_most_seconds = 1e9);

  // A fresh literal that, assumed, asserts `constraint` (named prefix_N).
  z3::expr guard(const z3::expr& constraint, const std::string& prefix);

  // "sat", "unsat", or "unknown (Z3's reason)".
  std::string describe(z3::check_result result) const;
  // Why the last `unknown` was: the time limit, an interrupt, the memory limit, or Z3 giving up
  // (then unknown_text() has its words).
  StopReason unknown_reason() const;
  std::string unknown_text() const;

 private:
  void set_timeout(double remaining_seconds);
  void dump(const z3::expr_vector& assumptions) const;
  void restore_assertions();

  z3::context& context_;
  const SolveOptions& options_;
  const Deadline& deadline_;
  z3::solver solver_;
  z3::params params_;
  unsigned timeout_ms_ = 0;
  std::size_t& checks_;
  std::size_t guards_ = 0;
  std::string last_unknown_;
  // What the solver held before a check that was cut short: the next check starts from a new
  // solver holding it (Z3 4.8.12 leaves a solver unsound after such a check).
  std::optional<z3::expr_vector> lost_from_;
};

// The Z3 settings that are process-wide (the memory high watermark): set once, on first use,
// before any solver is made.
void configure_z3_process(const SolveOptions& options);

}  // namespace dartplan::solve
