#include "incumbent.hpp"

#include <stdexcept>

namespace dartplan::solve {

std::optional<std::string> Incumbent::validate(const TimedPlan& plan) const {
  const std::string problem = checker_(plan);
  if (!problem.empty()) return problem;
  if (lower_bound_ && plan.makespan < *lower_bound_) {
    throw std::logic_error("a validated plan of makespan " + units_text(plan.makespan) +
                           " is shorter than the lower bound " + units_text(*lower_bound_) + ": the bound is wrong");
  }
  return std::nullopt;
}

std::optional<std::string> Incumbent::offer_seed(TimedPlan plan, SeedSource source) {
  if (auto problem = validate(plan)) return problem;
  if (seed_ && seed_->makespan <= plan.makespan) return std::nullopt;
  observer_.on_plan(plan, 0, to_string(source));
  seed_ = std::move(plan);
  seed_source_ = source;
  return std::nullopt;
}

std::optional<std::string> Incumbent::offer_solved(TimedPlan plan, std::size_t horizon,
                                                   const encodings::EncodingSize& size) {
  if (auto problem = validate(plan)) return problem;
  // A warm-started model may place actions the given plan lacks after its end: keep the better.
  if (solved_ && plan.makespan > solved_->makespan) return std::nullopt;
  solved_ = std::move(plan);
  stats_.horizon = horizon;
  stats_.size = size;
  observer_.on_plan(*solved_, horizon, "");
  return std::nullopt;
}

void Incumbent::adopt_seed() {
  if (seed_ && (!solved_ || seed_->makespan < solved_->makespan)) {
    solved_ = seed_;
    if (stats_.horizon == 0) stats_.found_by = to_string(seed_source_);
  }
}

SolveResult Incumbent::finish(Stop stop) {
  SolveResult result;
  result.outcome = stop.outcome;
  result.stop = stop.reason;
  result.reason = std::move(stop.text);
  result.lower_bound = lower_bound_;
  result.stats = stats_;
  if (stop.outcome != Outcome::kPlan && stop.outcome != Outcome::kNoPlan) return result;
  if (stop.outcome == Outcome::kPlan && solved_) {
    result.plan = *solved_;
    result.status = stop.status;
  }
  const bool solver_had_plan = stop.outcome == Outcome::kPlan && solved_;
  if (seed_ && (!solver_had_plan || seed_->makespan < solved_->makespan)) {
    result.outcome = Outcome::kPlan;
    result.plan = *seed_;
    result.status = MakespanStatus::kBestFound;
    result.stats.horizon = 0;
    result.stats.found_by = to_string(seed_source_);
    result.reason = "the plan of the " + result.stats.found_by + " (" +
                    std::string(solver_had_plan ? "shorter than the solver's" : "the solver found none") + "); " +
                    result.reason;
  }
  return result;
}

}  // namespace dartplan::solve
