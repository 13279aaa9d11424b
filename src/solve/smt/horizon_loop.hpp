#pragma once

// The incremental SMT loop: lengthen the horizon from the first one the encoding needs until
// the goal is satisfiable, then tighten the makespan at that horizon (MakespanBisection), on one
// solver whose horizon and bounds are assumption literals, so that what it learns survives.
// Where the encoding can take a plan, the search's plan is its first model (a warm start); the
// first check asks for the lower bound itself, which on tight bounds proves optimality at once.

#include <z3++.h>

#include <memory>
#include <optional>

#include "../deadline.hpp"
#include "../incumbent.hpp"
#include "../stop.hpp"
#include "dartplan/encodings/registry.hpp"
#include "dartplan/ground/ground_task.hpp"
#include "dartplan/ground/object_symmetry.hpp"
#include "dartplan/solve/solve_observer.hpp"
#include "dartplan/solve/solve_options.hpp"
#include "makespan_bisection.hpp"
#include "solver_session.hpp"

namespace dartplan::solve {

class HorizonLoop {
 public:
  HorizonLoop(const ground::GroundTask& task, const SolveOptions& options, z3::context& context,
              const Deadline& deadline, Incumbent& incumbent, SolveObserver& observer,
              const encodings::EncodingOptions& encoding_options);
  Stop run();
  // What encoding its first horizon is predicted to cost (before run() encodes it).
  encodings::PredictedCost first_horizon_cost() const;
  // run() stopped at once: the first horizon would not have fitted in the time left.
  bool did_not_start() const { return too_large_.has_value(); }
  // Before run(): no plan at the first horizon has a makespan below `units` (an earlier loop
  // over the same formula proved it), so its checks start there.
  void start_above(std::int64_t units) { first_floor_ = units; }
  // After run(): what it proved of the first horizon, no plan below this makespan (at least
  // what start_above() gave; nullopt where it did not reach that horizon's checks).
  std::optional<std::int64_t> first_horizon_floor() const { return first_floor_; }

 private:
  // The relaxed layer of the goal: step encodings need at least that many steps.
  std::size_t goal_layer() const;
  std::size_t first_horizon() const;
  // The horizon literal, and the order of interchangeable objects where the encoding has one.
  z3::expr ordered(const z3::expr& horizon);
  // One horizon: the warm start, the lower-bound probe, a plan below the best one, bisection.
  // nullopt: go on with the next horizon.
  std::optional<Stop> solve_horizon();
  // The warm start's check, once, if the formula is not too large; a Stop only for a plan that
  // fails validation. True in `gave_plan` if its model is the horizon's first plan.
  std::optional<Stop> warm_start(const z3::expr& horizon, bool& gave_plan);
  // At the first horizon only: is there a plan at the lower bound? Raises `proven_below` when not.
  std::optional<Stop> probe_lower_bound(const z3::expr& horizon, std::int64_t& proven_below);
  // After the solver ended a horizon with the best plan it can have there.
  std::optional<Stop> optimal_for_horizon();
  // The plan with interchangeable objects renamed into the order the encoding asks for.
  std::vector<encodings::PlannedAction> in_first_use_order(std::vector<encodings::PlannedAction> plan) const;
  // Why the loop ends without a proof: a limit, or the solver gave up.
  Stop stopped() const;

  const ground::GroundTask& task_;
  const SolveOptions& options_;
  const Deadline& deadline_;
  Incumbent& incumbent_;
  SolveObserver& observer_;
  // Where the encoding orders interchangeable objects, a warm start is renamed to that order.
  std::optional<ground::ObjectSymmetry> symmetry_;
  encodings::EncodingOptions encoding_options_;
  SolverSession session_;
  std::unique_ptr<encodings::Encoding> encoding_;
  std::unique_ptr<MakespanBisection> bisection_;
  std::optional<z3::expr_vector> warm_start_;
  std::size_t first_ = 1;
  bool probed_ = false;
  bool horizon_limit_ = false;
  std::optional<encodings::PredictedCost> too_large_;  // the first horizon's, where it was not started
  std::optional<std::int64_t> first_floor_;  // at the first horizon, no plan has a smaller makespan
  std::size_t unsat_steps_ = 0;  // the largest horizon proven to have no plan (none found before)
};

}  // namespace dartplan::solve
