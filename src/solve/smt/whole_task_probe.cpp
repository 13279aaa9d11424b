#include "whole_task_probe.hpp"

#include <string>

#include "dartplan/encodings/registry.hpp"
#include "horizon_loop.hpp"

namespace dartplan::solve {

const encodings::EncodingInfo* whole_task_encoding(const ground::GroundTask& task) {
  return encodings::first_encoding_expressing(task, [](const encodings::EncodingInfo& info) {
    return info.capabilities.orders_interchangeable && info.capabilities.warm_start;
  });
}

WholeTaskProbe::WholeTaskProbe(const ground::GroundTask& task, const SolveOptions& options, bool neighbourhoods_next,
                               z3::context& context, const Deadline& deadline, Incumbent& incumbent, SolveObserver& observer,
                               const encodings::EncodingOptions& encoding_options)
    : task_(task), options_(options), neighbourhoods_next_(neighbourhoods_next), context_(context), deadline_(deadline),
      incumbent_(incumbent), observer_(observer), encoding_options_(encoding_options), encoding_(whole_task_encoding(task)) {}

bool WholeTaskProbe::worth_again() const {
  return ended_at_ && incumbent_.best() && incumbent_.best()->makespan < *ended_at_ && !deadline_.passed();
}

std::optional<Stop> WholeTaskProbe::run(double share) {
  if (!options_.planner_picks_encoding || encoding_ == nullptr || options_.proof_probe_share <= 0 || options_.horizon) {
    return std::nullopt;
  }
  if (!neighbourhoods_next_ && encoding_->name == options_.encoding) return std::nullopt;  // the horizon loop does it
  // No probe where the first horizon is predicted to be more than a warm start is given (the
  // solver would start from nothing), nor where encoding it would take more than a quarter of the
  // probe's time: on 6 x 6 routes (112 k assertions, 2 s of 5.4) it decided nothing and the
  // neighbourhoods' lost time showed (2 of 3 seeds worse).
  const double seconds = share * deadline_.remaining();
  SolveOptions probe = options_;
  probe.encoding = encoding_->name;
  probe.anytime = false;
  probe.max_horizon = 1;  // the encoding's first horizon only
  const Deadline until(deadline_, deadline_.elapsed() + seconds);
  // Its checks' own timeouts end it, not an interrupt of the context, which the neighbourhoods'
  // solvers after it share (formulas this small keep to their timeouts).
  HorizonLoop loop(task_, probe, context_, until, incumbent_, observer_, encoding_options_);
  const encodings::PredictedCost cost = loop.first_horizon_cost();
  if (cost.assertions > static_cast<double>(options_.warm_start_max_assertions) || cost.seconds > seconds / 4) {
    return std::nullopt;
  }
  observer_.on_probe(encoding_->name, seconds, floor_);
  if (floor_) loop.start_above(*floor_);
  Stop stop = loop.run();
  floor_ = loop.first_horizon_floor();
  ended_at_.reset();
  if (stop.outcome == Outcome::kRejectedPlan) return stop;
  // With --anytime, a plan optimal for one horizon is a step: the rest may still find better.
  const bool decided = stop.outcome == Outcome::kPlan && stop.status != MakespanStatus::kBestFound;
  if (!decided || (options_.anytime && stop.status != MakespanStatus::kOptimal)) {
    if (!decided && incumbent_.best()) ended_at_ = incumbent_.best()->makespan;
    return std::nullopt;
  }
  stop.text = "the whole task in the " + encoding_->name + " encoding: " + stop.text;
  return stop;
}

}  // namespace dartplan::solve
