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

std::optional<Stop> probe_whole_task(const ground::GroundTask& task, const SolveOptions& options, bool neighbourhoods_next,
                                     z3::context& context, const Deadline& deadline, Incumbent& incumbent,
                                     SolveObserver& observer, const encodings::EncodingOptions& encoding_options) {
  const encodings::EncodingInfo* encoding = whole_task_encoding(task);
  if (!options.planner_picks_encoding || encoding == nullptr || options.proof_probe_share <= 0 || options.horizon) {
    return std::nullopt;
  }
  if (!neighbourhoods_next && encoding->name == options.encoding) return std::nullopt;  // the horizon loop does it
  // No probe where the first horizon is predicted to be more than a warm start is given (the
  // solver would start from nothing), nor where encoding it would take more than a quarter of the
  // probe's time: on 6 x 6 routes (112 k assertions, 2 s of 5.4) it decided nothing and the
  // neighbourhoods' lost time showed (2 of 3 seeds worse).
  const double seconds = options.proof_probe_share * deadline.remaining();
  SolveOptions probe = options;
  probe.encoding = encoding->name;
  probe.anytime = false;
  probe.max_horizon = 1;  // the encoding's first horizon only
  const Deadline until(deadline, deadline.elapsed() + seconds);
  // Its checks' own timeouts end it, not an interrupt of the context, which the neighbourhoods'
  // solvers after it share (formulas this small keep to their timeouts).
  HorizonLoop loop(task, probe, context, until, incumbent, observer, encoding_options);
  const encodings::PredictedCost cost = loop.first_horizon_cost();
  if (cost.assertions > static_cast<double>(options.warm_start_max_assertions) || cost.seconds > seconds / 4) {
    return std::nullopt;
  }
  observer.on_probe(encoding->name, seconds);
  Stop stop = loop.run();
  if (stop.outcome == Outcome::kRejectedPlan) return stop;
  // With --anytime, a plan optimal for one horizon is a step: the rest may still find better.
  const bool decided = stop.outcome == Outcome::kPlan && stop.status != MakespanStatus::kBestFound;
  if (!decided || (options.anytime && stop.status != MakespanStatus::kOptimal)) return std::nullopt;
  stop.text = "the whole task in the " + encoding->name + " encoding: " + stop.text;
  return stop;
}

}  // namespace dartplan::solve
