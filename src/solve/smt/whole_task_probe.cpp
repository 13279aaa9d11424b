#include "whole_task_probe.hpp"

#include <string>

#include "dartplan/encodings/registry.hpp"
#include "horizon_loop.hpp"

namespace dartplan::solve {
namespace {

// How many (condition, writer) pairs the task has: every condition literal of every action
// with each happening that adds or deletes its atom. The causal encoding's size grows with it
// (each is a support to choose or a threat to order).
std::size_t condition_writer_pairs(const ground::GroundTask& task) {
  std::size_t pairs = 0;
  auto count = [&](const ground::Conjunction& c) {
    for (const ground::Literal& l : c.literals) pairs += task.atom_adders[l.atom].size() + task.atom_deleters[l.atom].size();
  };
  for (const ground::GroundAction& action : task.actions) {
    count(task.happening(action.start).condition);
    if (action.end != action.start) count(task.happening(action.end).condition);
    count(action.invariant);
  }
  return pairs;
}

}  // namespace

std::optional<Stop> probe_whole_task(const ground::GroundTask& task, const SolveOptions& options, bool neighbourhoods_next,
                                     z3::context& context, const Deadline& deadline, Incumbent& incumbent,
                                     SolveObserver& observer, const encodings::EncodingOptions& encoding_options) {
  // An encoding that orders interchangeable objects and starts from the search's plan.
  const encodings::EncodingInfo* encoding = encodings::first_encoding_expressing(task, [](const encodings::EncodingInfo& info) {
    return info.capabilities.orders_interchangeable && info.capabilities.warm_start;
  });
  if (!options.planner_picks_encoding || encoding == nullptr || options.proof_probe_share <= 0 || options.horizon) {
    return std::nullopt;
  }
  if (!neighbourhoods_next && encoding->name == options.encoding) return std::nullopt;  // the horizon loop does it
  // One copy of each action takes about 2.5 assertions a (condition, writer) pair, encoded at
  // about 50 k a second (measured from 8.5 k assertions on 3 loops x 2 trains to 263 k on 8 x 8,
  // and IPC match-cellar and turn-and-open). No probe where that is more than a warm start is
  // given (the solver would start from nothing), nor where encoding would take more than a
  // quarter of the probe's time: on 6 x 6 routes (112 k, 2 s of 5.4) it decided nothing and the
  // neighbourhoods' lost time showed (2 of 3 seeds worse).
  const double seconds = options.proof_probe_share * deadline.remaining();
  const double assertions = 2.5 * static_cast<double>(condition_writer_pairs(task));
  constexpr double kAssertionsPerSecond = 50'000;
  if (assertions > static_cast<double>(options.warm_start_max_assertions) || assertions / kAssertionsPerSecond > seconds / 4) {
    return std::nullopt;
  }
  SolveOptions probe = options;
  probe.encoding = encoding->name;
  probe.anytime = false;
  probe.max_horizon = 1;  // the encoding's first horizon only
  const Deadline until(deadline, deadline.elapsed() + seconds);
  observer.on_probe(encoding->name, seconds);
  // Its checks' own timeouts end it, not an interrupt of the context, which the neighbourhoods'
  // solvers after it share (formulas this small keep to their timeouts).
  HorizonLoop loop(task, probe, context, until, incumbent, observer, encoding_options);
  Stop stop = loop.run();
  if (stop.outcome == Outcome::kRejectedPlan) return stop;
  // With --anytime, a plan optimal for one horizon is a step: the rest may still find better.
  const bool decided = stop.outcome == Outcome::kPlan && stop.status != MakespanStatus::kBestFound;
  if (!decided || (options.anytime && stop.status != MakespanStatus::kOptimal)) return std::nullopt;
  stop.text = "the whole task in the " + encoding->name + " encoding: " + stop.text;
  return stop;
}

}  // namespace dartplan::solve
