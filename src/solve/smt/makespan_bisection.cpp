#include "makespan_bisection.hpp"

#include <set>

#include "plan_extraction.hpp"

namespace dartplan::solve {

std::optional<std::string> MakespanBisection::accept_model() {
  return incumbent_.offer_solved(extract_plan(task_, session_.solver().get_model(), encoding_), encoding_.steps(),
                                 encoding_.size());
}

z3::expr MakespanBisection::at_most(std::int64_t units) {
  return session_.guard(encoding_.makespan() <= session_.context().int_val(units), "bound");
}

z3::check_result MakespanBisection::check(const z3::expr_vector& assumptions, std::optional<std::int64_t> bound,
                                          double at_most_seconds, const std::string& label) {
  const z3::check_result r = session_.check(assumptions, at_most_seconds);
  observer_.on_check(encoding_.steps(), bound, label + session_.describe(r), encoding_.size(), deadline_.elapsed());
  return r;
}

std::optional<Stop> MakespanBisection::tighten(const z3::expr& horizon, std::int64_t& proven_below) {
  for (;;) {
    const std::int64_t best = incumbent_.solved()->makespan;
    if (best <= proven_below) {
      if (auto problem = drop_useless_actions(horizon)) return Stop::rejected(*problem);
      if (incumbent_.meets_lower_bound(*incumbent_.solved())) {
        return Stop::plan(StopReason::kMeetsLowerBound, "the makespan equals the lower bound", MakespanStatus::kOptimal);
      }
      return std::nullopt;
    }
    // Anytime: a plan proven optimal for an earlier horizon keeps that status.
    const MakespanStatus status =
        incumbent_.stats().proven_horizon > 0 ? MakespanStatus::kOptimalForHorizon : MakespanStatus::kBestFound;
    if (deadline_.passed()) return Stop::plan(deadline_.reason(), deadline_.reason_text(), status);
    const std::int64_t mid = proven_below + (best - 1 - proven_below) / 2;
    z3::expr_vector assumptions(session_.context());
    assumptions.push_back(horizon);
    assumptions.push_back(at_most(mid));
    const z3::check_result t = check(assumptions, mid);
    if (t == z3::unknown) {
      const StopReason why = session_.unknown_reason();
      const std::string text = why == StopReason::kSolverGaveUp ? "stopped: " + session_.unknown_text() : session_.unknown_text();
      return Stop::plan(why, text, status);
    }
    if (t == z3::unsat) {
      proven_below = mid + 1;
      continue;
    }
    if (auto problem = accept_model()) return Stop::rejected(*problem);
  }
}

std::optional<std::string> MakespanBisection::drop_useless_actions(const z3::expr& horizon) {
  for (;;) {
    const TimedPlan& plan = *incumbent_.solved();
    std::set<ground::ActionId> distinct;
    for (const TimedStep& step : plan.steps) distinct.insert(step.action);
    if (distinct.size() == plan.steps.size() || deadline_.passed()) return std::nullopt;
    const z3::expr fewer = session_.guard(encoding_.at_most_actions(plan.steps.size() - 1), "fewer");
    z3::expr_vector assumptions(session_.context());
    assumptions.push_back(horizon);
    assumptions.push_back(at_most(plan.makespan));
    assumptions.push_back(fewer);
    if (session_.check(assumptions) != z3::sat) return std::nullopt;
    if (auto problem = accept_model()) return problem;
  }
}

}  // namespace dartplan::solve
