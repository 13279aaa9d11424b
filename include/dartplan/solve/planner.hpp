#pragma once

// The planner of one ground task: the bounds' proofs first, then the sequential search's plan
// (the answer where it meets the lower bound), then the incremental SMT loop (horizons, then
// the makespan bisected, on one solver). Beside them, on a thread of its own, projections onto
// a few goal objects may prove that no plan exists (projection_proof.hpp). Every plan found is
// validated as it will be printed before it counts.

#include <z3++.h>

#include <atomic>
#include <memory>

#include "dartplan/ground/ground_task.hpp"
#include "dartplan/solve/lazy_context.hpp"
#include "dartplan/solve/solve_observer.hpp"
#include "dartplan/solve/solve_options.hpp"
#include "dartplan/solve/solve_result.hpp"

namespace dartplan::solve {

class Planner {
 public:
  // `context`, when given, is shared with other planners (one per part of a task, on one
  // thread): creating a Z3 context per part would cost more than solving the small ones.
  Planner(const ground::GroundTask& task, SolveOptions options, SolveObserver& observer, PlanChecker checker,
          std::shared_ptr<LazyContext> context = nullptr);
  SolveResult solve();
  // Stops the search at the next opportunity; safe to call from another thread.
  void interrupt();

 private:
  const ground::GroundTask& task_;
  SolveOptions options_;
  SolveObserver& observer_;
  PlanChecker checker_;
  std::shared_ptr<LazyContext> context_;  // declared before everything that holds expressions
  std::atomic<bool> interrupted_{false};
};

}  // namespace dartplan::solve
