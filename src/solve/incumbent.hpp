#pragma once

// The best validated plans so far and the result they make. The sequential search's plan (the
// seed) and the solver's own best are kept apart: the solver bisects below its own plan, and
// the seed is the answer where the solver has none or a longer one. Every plan is validated as
// printed before it counts; a validated plan below the lower bound means the bound is wrong and
// stops the run (std::logic_error).

#include <cstdint>
#include <optional>
#include <string>

#include "dartplan/solve/solve_observer.hpp"
#include "dartplan/solve/solve_result.hpp"
#include "search_seed.hpp"
#include "stop.hpp"

namespace dartplan::solve {

class Incumbent {
 public:
  Incumbent(PlanChecker checker, SolveObserver& observer) : checker_(std::move(checker)), observer_(observer) {}

  void set_lower_bound(std::int64_t bound) { lower_bound_ = bound; }
  std::optional<std::int64_t> lower_bound() const { return lower_bound_; }

  // Each returns the validator's words if the plan is invalid (and keeps nothing), else nullopt.
  // A seed is kept if it is shorter than the one before.
  std::optional<std::string> offer_seed(TimedPlan plan, SeedSource source);
  // A plan of the solver at `horizon` steps, kept unless longer than its best so far.
  std::optional<std::string> offer_solved(TimedPlan plan, std::size_t horizon, const encodings::EncodingSize& size);
  // The solver starts from the seed (a warm start): the seed is its first plan.
  void adopt_seed();

  const std::optional<TimedPlan>& seed() const { return seed_; }
  // The solver's best plan (the seed, once adopted).
  const std::optional<TimedPlan>& solved() const { return solved_; }
  // The shorter of the seed and the solver's plan (the solver's at equal makespans).
  const std::optional<TimedPlan>& best() const {
    return seed_ && (!solved_ || seed_->makespan < solved_->makespan) ? seed_ : solved_;
  }
  bool meets_lower_bound(const TimedPlan& plan) const { return lower_bound_ && plan.makespan == *lower_bound_; }

  SolveStats& stats() { return stats_; }
  // The answer: the solver's plan with the stop's status, or the seed where it is shorter or
  // the solver has none (then only the best found, and the reason says so).
  SolveResult finish(Stop stop);

 private:
  std::optional<std::string> validate(const TimedPlan& plan) const;

  PlanChecker checker_;
  SolveObserver& observer_;
  std::optional<std::int64_t> lower_bound_;
  std::optional<TimedPlan> seed_;
  SeedSource seed_source_ = SeedSource::kSequential;
  std::optional<TimedPlan> solved_;
  SolveStats stats_;
};

}  // namespace dartplan::solve
