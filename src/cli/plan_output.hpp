#pragma once

// Where and how the solve command prints its answer: the plan in IPC format or as JSON, on
// stdout or into --out (checked for writability before any solving starts).

#include <optional>
#include <string>

#include "dartplan/ground/ground_task.hpp"
#include "dartplan/solve/solve_result.hpp"

namespace dartplan::cli {

class PlanOutput {
 public:
  // Throws pddl::FileError (with the system's reason) if `out` cannot be written.
  PlanOutput(bool json, std::optional<std::string> out);
  // Writes the result's plan; throws pddl::FileError if that fails.
  void write(const ground::GroundTask& task, const solve::SolveResult& result) const;
  // Without a plan (unsolvable, none within the limits): with --json, the status object (plan
  // and makespan null, status, reason, bound, statistics); in IPC format, nothing.
  void write_no_plan(const ground::GroundTask& task, const solve::SolveResult& result) const;

 private:
  bool json_;
  std::optional<std::string> out_;
};

}  // namespace dartplan::cli
