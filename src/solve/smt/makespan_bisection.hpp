#pragma once

// Tightening the makespan at one horizon, on one solver: between what is proven impossible and
// the solver's best plan, each check assumes the horizon literal and "makespan ≤ mid". Every
// model becomes a plan through the incumbent (validated as printed). Also asks, once the
// makespan is settled, for plans with fewer actions at the same makespan.

#include <z3++.h>

#include <cstdint>
#include <optional>
#include <string>

#include "../deadline.hpp"
#include "../incumbent.hpp"
#include "../stop.hpp"
#include "dartplan/encodings/encoding.hpp"
#include "dartplan/ground/ground_task.hpp"
#include "dartplan/solve/solve_observer.hpp"
#include "solver_session.hpp"

namespace dartplan::solve {

class MakespanBisection {
 public:
  MakespanBisection(const ground::GroundTask& task, SolverSession& session, encodings::Encoding& encoding,
                    Incumbent& incumbent, SolveObserver& observer, const Deadline& deadline)
      : task_(task), session_(session), encoding_(encoding), incumbent_(incumbent), observer_(observer),
        deadline_(deadline) {}

  // The solver's model as a plan, offered to the incumbent; the validator's words if invalid.
  std::optional<std::string> accept_model();
  // An assumption literal: the makespan is at most `units`.
  z3::expr at_most(std::int64_t units);
  // A check under `assumptions`, reported to the observer with `bound` (the makespan asked for).
  z3::check_result check(const z3::expr_vector& assumptions, std::optional<std::int64_t> bound,
                         double at_most_seconds = 1e9, const std::string& label = "");

  // Bisects below the solver's best plan at this horizon, knowing no plan is shorter than
  // `proven_below`, which it raises as it proves more. nullopt: that plan is now optimal for the
  // horizon. Otherwise why it ended: the plan meets the lower bound (optimal), a limit, or a
  // plan failed validation.
  std::optional<Stop> tighten(const z3::expr& horizon, std::int64_t& proven_below);
  // The solver does not care how many actions a plan has; a plan that repeats a ground action
  // (a turnout thrown and thrown back) usually carries useless ones. Asks for fewer actions at
  // the same makespan until none are left to drop. The validator's words if a plan fails.
  std::optional<std::string> drop_useless_actions(const z3::expr& horizon);

 private:
  const ground::GroundTask& task_;
  SolverSession& session_;
  encodings::Encoding& encoding_;
  Incumbent& incumbent_;
  SolveObserver& observer_;
  const Deadline& deadline_;
};

}  // namespace dartplan::solve
