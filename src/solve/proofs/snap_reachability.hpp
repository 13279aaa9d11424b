#pragma once

// Every sequence of snap actions of a projected task, explored with duplicate detection: if none
// reaches the goal, no plan exists (see snap_projection.hpp for why).

#include <atomic>
#include <chrono>
#include <cstdint>

#include "snap_projection.hpp"

namespace dartplan::solve::proofs {

struct ReachabilityLimits {
  std::uint64_t max_states = 2'000'000;
  const std::atomic<bool>* stop = nullptr;  // checked every few hundred states, as is `until`
  std::chrono::steady_clock::time_point until = std::chrono::steady_clock::time_point::max();
};

struct Reachability {
  enum class Verdict { kGoalReachable, kGoalUnreachable, kGaveUp };
  Verdict verdict = Verdict::kGaveUp;
  std::uint64_t states = 0;  // distinct states seen
};

// A state holds the atoms true and the durative actions running, each once or more than once
// (ends of one running more than once may leave it running or not: an over-approximation that
// keeps the space finite).
Reachability explore_snap_sequences(const ProjectedTask& task, const ReachabilityLimits& limits);

}  // namespace dartplan::solve::proofs
