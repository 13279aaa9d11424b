#include "horizon_loop.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

namespace dartplan::solve {

HorizonLoop::HorizonLoop(const ground::GroundTask& task, const SolveOptions& options, z3::context& context,
                         const Deadline& deadline, Incumbent& incumbent, SolveObserver& observer,
                         const encodings::EncodingOptions& encoding_options)
    : task_(task), options_(options), deadline_(deadline), incumbent_(incumbent), observer_(observer),
      encoding_options_(encoding_options), session_(context, options, deadline, incumbent.stats().checks),
      encoding_(nullptr), bisection_(nullptr) {
  const encodings::EncodingInfo* info = encodings::find_encoding(options.encoding);
  if (encoding_options_.fixed.empty() && options.order_interchangeable_objects && info != nullptr &&
      info->capabilities.orders_interchangeable) {
    symmetry_.emplace(task);
    encoding_options_.interchangeable = symmetry_->classes();
  }
  encoding_ = encodings::make_encoding(options.encoding, task, context, session_.solver(), encoding_options_);
  bisection_ = std::make_unique<MakespanBisection>(task, session_, *encoding_, incumbent, observer, deadline);
}

std::vector<encodings::PlannedAction> HorizonLoop::in_first_use_order(std::vector<encodings::PlannedAction> plan) const {
  if (encoding_options_.interchangeable.empty()) return plan;
  std::vector<std::pair<ground::ActionId, std::int64_t>> starts;
  for (const encodings::PlannedAction& p : plan) starts.emplace_back(p.action, p.start);
  const std::vector<pddl::ObjectId> renaming = symmetry_->first_use_order(starts);
  std::vector<encodings::PlannedAction> renamed = plan;
  for (encodings::PlannedAction& p : renamed) {
    const std::optional<ground::ActionId> image = symmetry_->image(p.action, renaming);
    if (!image) return plan;  // cannot happen for a renaming within the classes
    p.action = *image;
  }
  return renamed;
}

std::size_t HorizonLoop::goal_layer() const {
  std::size_t first = SIZE_MAX;
  for (const ground::Conjunction& disjunct : task_.goal) {
    std::size_t layers = 1;
    for (const ground::Literal& l : disjunct.literals) {
      if (l.positive) layers = std::max<std::size_t>(layers, task_.atom(l.atom).layer);
    }
    first = std::min(first, layers);
  }
  return first;
}

std::size_t HorizonLoop::first_horizon() const {
  return options_.horizon ? *options_.horizon : encoding_->first_horizon(goal_layer());
}

encodings::PredictedCost HorizonLoop::first_horizon_cost() const { return encoding_->predicted_cost(first_horizon()); }

Stop HorizonLoop::run() {
  if (!encoding_options_.interchangeable.empty()) {
    std::vector<std::vector<std::string>> names;
    for (const auto& members : encoding_options_.interchangeable) {
      names.emplace_back();
      for (const pddl::ObjectId o : members) names.back().push_back(task_.problem->objects[o.index()].name);
    }
    observer_.on_interchangeable(names);
  }
  first_ = first_horizon();
  observer_.on_start(incumbent_.lower_bound(), first_);
  // A first horizon that could not be encoded in the time left even were its prediction twice
  // too high is not started: building it would only fill memory until the limit (the paper
  // suite's p71, 101 k actions, without a search plan: 257 M assertions predicted in the causal
  // encoding, 8.5 GB reached in 150 s; 3.4 G in the parallel one, 18.4 GB).
  const encodings::PredictedCost cost = encoding_->predicted_cost(first_);
  if (encoding_->steps() == 0 && !deadline_.passed() && cost.seconds > 2 * deadline_.remaining()) {
    too_large_ = cost;
    return stopped();
  }
  while (encoding_->steps() < first_) {
    if (deadline_.passed()) return stopped();
    encoding_->add_step();
  }
  // Where the encoding can start from a given plan, the search's plan is the first answer, and
  // (assumed once) a model from which the solver's search goes on.
  if (incumbent_.seed() && encodings::find_encoding(options_.encoding)->capabilities.warm_start) {
    incumbent_.adopt_seed();  // unless large-neighbourhood search found better
    std::vector<encodings::PlannedAction> planned;
    for (const TimedStep& step : incumbent_.solved()->steps) planned.push_back({step.action, step.start, step.duration});
    warm_start_ = encoding_->plan_literals(in_first_use_order(std::move(planned)));
  }
  for (;;) {
    if (deadline_.passed()) return stopped();
    if (std::optional<Stop> stop = solve_horizon()) return *stop;
    if (encoding_->steps() >= options_.max_horizon) {
      horizon_limit_ = true;
      return stopped();
    }
    encoding_->add_step();
  }
}

z3::expr HorizonLoop::ordered(const z3::expr& horizon) {
  const std::optional<z3::expr> order = encoding_->ordering_literal();
  return order ? session_.guard(horizon && *order, "ordered_horizon") : horizon;
}

std::optional<Stop> HorizonLoop::solve_horizon() {
  // Checks that may prove or that start from a plan (renamed into first-use order) assume the
  // order of interchangeable objects; the search for a first plan does not.
  const z3::expr free_horizon = encoding_->horizon_literal();
  const z3::expr horizon = ordered(free_horizon);
  observer_.on_encoded(encoding_->steps(), encoding_->size(), deadline_.elapsed());
  incumbent_.stats().size = encoding_->size();  // also when the plan is the sequential search's
  bool warm = false;
  if (std::optional<Stop> rejected = warm_start(horizon, warm)) return rejected;
  std::int64_t proven_below = *incumbent_.lower_bound();  // at this horizon, no plan has a smaller makespan
  const bool at_first = encoding_->steps() == first_;
  if (at_first && first_floor_) proven_below = std::max(proven_below, *first_floor_);
  // What the first horizon's checks proved, kept for a later loop over the same formula.
  auto proved = [&](std::optional<Stop> stop) {
    if (at_first) first_floor_ = proven_below;
    return stop;
  };
  // A floor above the lower bound already says the bound has no plan.
  if (at_first && !probed_ && proven_below <= *incumbent_.lower_bound()) {
    if (std::optional<Stop> stop = probe_lower_bound(horizon, proven_below)) return proved(std::move(stop));
  }
  z3::expr_vector assumptions(session_.context());
  const std::optional<TimedPlan>& best = incumbent_.solved();
  assumptions.push_back(best ? horizon : free_horizon);
  std::optional<std::int64_t> below;
  if (best) below = best->makespan - 1;
  if (below) assumptions.push_back(bisection_->at_most(*below));
  // After a warm start the model is the given plan: asking for just below it first costs more
  // than bisecting at once (measured on routes through passing loops).
  const z3::check_result r = warm ? z3::sat : bisection_->check(assumptions, below);
  if (r == z3::unknown) return proved(stopped());
  if (r == z3::sat) {
    if (!warm) {
      if (auto problem = bisection_->accept_model()) return Stop::rejected(*problem);
    }
    if (std::optional<Stop> stop = bisection_->tighten(horizon, proven_below)) return proved(std::move(stop));
    return proved(optimal_for_horizon());
  }
  // No shorter plan at this horizon than the one found at a smaller one or by the search.
  if (best) {
    proven_below = best->makespan;
    return proved(optimal_for_horizon());
  }
  // A bounded proof, never more: a longer horizon may have a plan.
  unsat_steps_ = encoding_->steps();
  if (options_.horizon) return Stop::no_plan(StopReason::kNoPlanAtHorizon, "no plan " + encoding_->no_plan_within(unsat_steps_));
  return std::nullopt;
}

std::optional<Stop> HorizonLoop::warm_start(const z3::expr& horizon, bool& gave_plan) {
  if (!warm_start_) return std::nullopt;
  const std::optional<z3::expr_vector> literals = std::move(warm_start_);
  warm_start_.reset();
  if (encoding_->size().assertions > options_.warm_start_max_assertions) {
    observer_.on_check(encoding_->steps(), std::nullopt, "warm start skipped (formula too large)", encoding_->size(),
                       deadline_.elapsed());
    return std::nullopt;
  }
  z3::expr_vector assumptions(session_.context());
  assumptions.push_back(horizon);
  for (const z3::expr& l : *literals) assumptions.push_back(l);
  if (bisection_->check(assumptions, std::nullopt, 1e9, "warm start: ") != z3::sat) return std::nullopt;
  if (auto problem = bisection_->accept_model()) return Stop::rejected(*problem);
  gave_plan = true;
  return std::nullopt;
}

std::optional<Stop> HorizonLoop::probe_lower_bound(const z3::expr& horizon, std::int64_t& proven_below) {
  probed_ = true;
  // Later horizons skip it: there an unsatisfiable bound only doubles the work.
  const std::int64_t bound = *incumbent_.lower_bound();
  z3::expr_vector assumptions(session_.context());
  assumptions.push_back(horizon);
  assumptions.push_back(bisection_->at_most(bound));
  const z3::check_result o = bisection_->check(assumptions, bound, options_.time_limit_seconds * options_.bound_probe_share);
  if (o == z3::unknown && deadline_.passed()) return stopped();
  if (o == z3::unsat) proven_below = bound + 1;
  if (o != z3::sat) return std::nullopt;
  if (auto problem = bisection_->accept_model()) return Stop::rejected(*problem);
  if (auto problem = bisection_->drop_useless_actions(horizon)) return Stop::rejected(*problem);
  return Stop::plan(StopReason::kMeetsLowerBound, "the makespan equals the lower bound", MakespanStatus::kOptimal);
}

std::optional<Stop> HorizonLoop::optimal_for_horizon() {
  incumbent_.stats().proven_horizon = encoding_->steps();
  if (options_.anytime && !options_.horizon) return std::nullopt;
  return Stop::plan(StopReason::kNoShorterAtHorizon, "no shorter plan with " + std::to_string(encoding_->steps()) + " steps",
                    MakespanStatus::kOptimalForHorizon);
}

Stop HorizonLoop::stopped() const {
  StopReason why = deadline_.passed() ? deadline_.reason() : session_.unknown_reason();
  std::string text = deadline_.passed() ? deadline_.reason_text() : session_.unknown_text();
  if (horizon_limit_) {
    why = StopReason::kHorizonLimit;
    text = "the horizon limit, " + std::to_string(options_.max_horizon) + " steps";
  }
  if (too_large_) {
    why = StopReason::kTimeLimit;
    std::ostringstream out;
    out << "horizon " << first_ << " of the " << options_.encoding << " encoding (predicted: " << std::setprecision(3)
        << too_large_->assertions << " assertions, " << std::fixed << std::setprecision(1) << too_large_->seconds
        << " s to encode) does not fit in the " << std::max(0.0, deadline_.remaining()) << " s left";
    text = out.str();
    if (!incumbent_.solved()) return Stop::no_plan(why, text);
  }
  // Anytime: a plan proven optimal for an earlier horizon keeps that status.
  const MakespanStatus status =
      incumbent_.stats().proven_horizon > 0 ? MakespanStatus::kOptimalForHorizon : MakespanStatus::kBestFound;
  if (incumbent_.solved()) return Stop::plan(why, "stopped: " + text, status);
  if (unsat_steps_ > 0) {
    return Stop::no_plan(why, "none " + encoding_->no_plan_within(unsat_steps_) + " (proven), then " + text + " at " +
                                  std::to_string(encoding_->steps()) + " steps");
  }
  return Stop::no_plan(why, "no plan found (" + std::to_string(encoding_->steps()) + " steps tried; " + text + ")");
}

}  // namespace dartplan::solve
