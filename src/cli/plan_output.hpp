#pragma once

// Where and how the solve command prints its answer: the plan in IPC format or as JSON, on
// stdout or into --out (checked for writability before any solving starts).

#include <optional>
#include <string>

#include "dartplan/ground/ground_task.hpp"
#include "dartplan/solve/solve_result.hpp"

namespace dartplan::cli {

// What the facts an unsolvable answer's projection lacks say, in the railway domain's words.
std::string missing_facts_text(const solve::MissingFacts& missing);

// With --anytime, every improvement is written as it is found: on stdout, in IPC format after a
// "; improvement N" comment line, or with --json as one JSON object per line ("event":
// "improvement"); into --out, the file is replaced by each (a new file renamed over it, so it
// always holds one whole plan). The final answer follows as usual, then nothing more: an
// improvement reported after it (a planner thread abandoned at the deadline) is dropped.
class PlanOutput {
 public:
  // Throws pddl::FileError (with the system's reason) if `out` cannot be written.
  PlanOutput(bool json, std::optional<std::string> out, bool anytime = false);
  // Writes the result's plan; throws pddl::FileError if that fails.
  void write(const ground::GroundTask& task, const solve::SolveResult& result) const;
  // Without a plan (unsolvable, none within the limits): with --json, the status object (plan
  // and makespan null, status, reason, bound, statistics); in IPC format, nothing.
  void write_no_plan(const ground::GroundTask& task, const solve::SolveResult& result) const;
  // With --json, the answer when the solver was abandoned before any plan: status and reason
  // only (its statistics are not known then).
  void write_abandoned(const std::string& why) const;
  // An improvement, if streaming (--anytime); safe to call from the planner's thread.
  void write_improvement(const ground::GroundTask& task, const solve::TimedPlan& plan, const std::string& found_by,
                         double seconds) const;

 private:
  void emit(const std::string& text, bool final) const;
  void write_final_json(const ground::GroundTask& task, const solve::SolveResult& result) const;

  bool json_;
  std::optional<std::string> out_;
  bool anytime_;
  mutable std::size_t improvements_ = 0;  // written by one thread: the progress log's, under its lock
  mutable bool closed_ = false;
};

}  // namespace dartplan::cli
