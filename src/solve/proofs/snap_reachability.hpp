#pragma once

// Every sequence of snap actions of a projected task, explored with duplicate detection: if none
// reaches the goal, no plan exists (see snap_projection.hpp for why).

#include <atomic>
#include <chrono>
#include <cstdint>
#include <vector>

#include "snap_projection.hpp"

namespace dartplan::solve::proofs {

// A state of a projected task: the atoms true (bits by atom index) and the durative actions
// running, sorted by index, kManyTimes set on those running more than once.
struct SnapState {
  static constexpr std::uint32_t kManyTimes = 1U << 31;
  std::vector<std::uint64_t> atoms;
  std::vector<std::uint32_t> running;

  bool has(std::uint32_t a) const { return ((atoms[a / 64] >> (a % 64)) & 1U) != 0; }
  void set(std::uint32_t a, bool value) {
    if (value) {
      atoms[a / 64] |= std::uint64_t{1} << (a % 64);
    } else {
      atoms[a / 64] &= ~(std::uint64_t{1} << (a % 64));
    }
  }
};

struct ReachabilityLimits {
  std::uint64_t max_states = 2'000'000;
  bool keep_states = false;  // hand back every state reached when the goal is unreachable
  bool keep_path = false;    // hand back the snaps that lead to the goal when it is reachable
  const std::atomic<bool>* stop = nullptr;  // checked every few hundred states, as is `until`
  std::chrono::steady_clock::time_point until = std::chrono::steady_clock::time_point::max();
};

struct Reachability {
  enum class Verdict { kGoalReachable, kGoalUnreachable, kGaveUp };
  Verdict verdict = Verdict::kGaveUp;
  std::uint64_t states = 0;  // distinct states seen
  std::vector<SnapState> reached;  // all of them, with keep_states and kGoalUnreachable
  std::vector<std::uint32_t> path;  // into ProjectedTask::snaps, with keep_path and kGoalReachable
};

// A state holds the atoms true and the durative actions running, each once or more than once
// (ends of one running more than once may leave it running or not: an over-approximation that
// keeps the space finite).
Reachability explore_snap_sequences(const ProjectedTask& task, const ReachabilityLimits& limits);

}  // namespace dartplan::solve::proofs
