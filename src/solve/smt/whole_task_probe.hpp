#pragma once

// A short try of the whole task's first horizon in an encoding that orders interchangeable
// objects (SolveOptions::proof_probe_share), before large-neighbourhood search or a horizon loop
// in another encoding. Neighbourhoods hold executions fixed and so lose that ordering and the
// unary-resource holders' (IPC match-cellar 1: 47 s of timed-out neighbourhoods against 0.4 s
// for the whole task); the parallel encoding has neither (temporal machine shop).

#include <z3++.h>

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

// The answer where the probe decides (a plan optimal for that horizon, or meeting the bound;
// a rejected plan too), else nothing; `neighbourhoods_next` says whether large-neighbourhood
// search follows (else the probe is skipped where the horizon loop uses the same encoding).
std::optional<Stop> probe_whole_task(const ground::GroundTask& task, const SolveOptions& options, bool neighbourhoods_next,
                                     z3::context& context, const Deadline& deadline, Incumbent& incumbent,
                                     SolveObserver& observer, const encodings::EncodingOptions& encoding_options);

}  // namespace dartplan::solve
