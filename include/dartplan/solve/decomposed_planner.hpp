#pragma once

#include <atomic>
#include <vector>

#include "dartplan/ground/decomposition.hpp"
#include "dartplan/ground/ground_task.hpp"
#include "dartplan/solve/planner.hpp"

namespace dartplan::solve {

// Solves a task part by part when it splits into independent parts (ground::split_independent):
// each part with its own Planner, the plans put together and validated as a whole. The
// makespan's status is that of the part(s) that set it. A task that does not split is solved
// by one Planner as it is. Parts are solved on SolveOptions::threads threads (0: one per core).
class DecomposedPlanner {
 public:
  DecomposedPlanner(const ground::GroundTask& task, SolveOptions options, SolveObserver& observer, PlanChecker checker);
  SolveResult solve();
  // Stops the search at the next opportunity; safe to call from another thread.
  void interrupt();

 private:
  SolveResult solve_whole();
  // Each part's result, in part order; rethrows the first exception a worker met.
  std::vector<SolveResult> solve_parts(const std::vector<ground::TaskPart>& parts, double started_at);
  // The parts' plans as one plan of the task, validated; the first part without a plan otherwise.
  SolveResult merge(const std::vector<ground::TaskPart>& parts, std::vector<SolveResult> results) const;

  const ground::GroundTask& task_;
  SolveOptions options_;
  SolveObserver& observer_;
  PlanChecker checker_;
  std::atomic<bool> interrupted_{false};
  std::atomic<Planner*> whole_{nullptr};        // when the task does not split
  std::vector<std::atomic<Planner*>> current_;  // by worker thread
};

}  // namespace dartplan::solve
