#pragma once

// The time a solve may take, and whether it was interrupted: every part of the planner asks it
// before starting more work.

#include <atomic>
#include <algorithm>
#include <chrono>

#include "dartplan/solve/solve_result.hpp"

namespace dartplan::solve {

class Deadline {
 public:
  Deadline(double limit_seconds, const std::atomic<bool>& interrupted)
      : started_(std::chrono::steady_clock::now()), limit_(limit_seconds), interrupted_(interrupted) {}

  // The same clock, stopping `limit_seconds` after its start (no later than `outer`).
  Deadline(const Deadline& outer, double limit_seconds)
      : started_(outer.started_), limit_(std::min(limit_seconds, outer.limit_)), interrupted_(outer.interrupted_) {}

  double elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count(); }
  double limit() const { return limit_; }
  double remaining() const { return limit_ - elapsed(); }
  bool interrupted() const { return interrupted_.load(); }
  const std::atomic<bool>& interrupt_flag() const { return interrupted_; }
  bool passed() const { return interrupted() || elapsed() >= limit_; }
  // Why work stops once passed(): an interrupt, or the time limit.
  StopReason reason() const { return interrupted() ? StopReason::kInterrupted : StopReason::kTimeLimit; }
  const char* reason_text() const { return interrupted() ? "interrupted" : "time limit"; }
  std::chrono::steady_clock::time_point at(double seconds_from_start) const {
    return started_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(seconds_from_start));
  }

 private:
  std::chrono::steady_clock::time_point started_;
  double limit_;
  const std::atomic<bool>& interrupted_;
};

}  // namespace dartplan::solve
