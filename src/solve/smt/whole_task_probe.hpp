#pragma once

// A short try of the whole task's first horizon in an encoding that orders interchangeable
// objects (SolveOptions::proof_probe_share), before large-neighbourhood search or a horizon loop
// in another encoding, and another after the neighbourhoods where they found better. Neighbourhoods hold executions fixed and so lose that ordering and the
// unary-resource holders' (IPC match-cellar 1: 47 s of timed-out neighbourhoods against 0.4 s
// for the whole task); the parallel encoding has neither (temporal machine shop).

#include <z3++.h>

#include <cstdint>
#include <optional>

#include "../deadline.hpp"
#include "../incumbent.hpp"
#include "../stop.hpp"
#include "dartplan/encodings/encoding.hpp"
#include "dartplan/encodings/registry.hpp"
#include "dartplan/ground/ground_task.hpp"
#include "dartplan/solve/solve_observer.hpp"
#include "dartplan/solve/solve_options.hpp"

namespace dartplan::solve {

// The first encoding that expresses the task, orders interchangeable objects and starts from a
// given plan (causal); nullptr if none does.
const encodings::EncodingInfo* whole_task_encoding(const ground::GroundTask& task);

// The whole task's first horizon, tried for a share of the time, and tried again after others
// found a better plan: the first try's bisection often ends (its time spent) a little above
// what it proved, and the plan large-neighbourhood search then finds may lie in between (3 x 2
// routes, seed 1: no plan below 213.7 proven, 226.6 found; the neighbourhoods' 215.0 was then
// proven optimal for the horizon by a few short checks).
class WholeTaskProbe {
 public:
  // `neighbourhoods_next` says whether large-neighbourhood search follows (else the probe is
  // skipped where the horizon loop uses the same encoding).
  WholeTaskProbe(const ground::GroundTask& task, const SolveOptions& options, bool neighbourhoods_next, z3::context& context,
                 const Deadline& deadline, Incumbent& incumbent, SolveObserver& observer,
                 const encodings::EncodingOptions& encoding_options);

  // The answer where the probe decides (a plan optimal for that horizon, or meeting the bound;
  // a rejected plan too), else nothing. With `share` of the time left.
  std::optional<Stop> run(double share);
  // Whether another try can start where the last left off: one ran without deciding, and the
  // best plan is now shorter than when it ended.
  bool worth_again() const;

 private:
  const ground::GroundTask& task_;
  const SolveOptions& options_;
  bool neighbourhoods_next_;
  z3::context& context_;
  const Deadline& deadline_;
  Incumbent& incumbent_;
  SolveObserver& observer_;
  const encodings::EncodingOptions& encoding_options_;
  const encodings::EncodingInfo* encoding_;
  std::optional<std::int64_t> floor_;     // what the tries proved: no plan at the horizon below it
  std::optional<std::int64_t> ended_at_;  // the best makespan when the last try ended undecided
};

}  // namespace dartplan::solve
