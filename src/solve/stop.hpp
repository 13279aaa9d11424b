#pragma once

// How a part of the planner ends: what it answers and why, in a word and in words.

#include <string>
#include <utility>

#include "dartplan/solve/solve_result.hpp"

namespace dartplan::solve {

struct Stop {
  Outcome outcome = Outcome::kNoPlan;
  StopReason reason = StopReason::kTimeLimit;
  std::string text;
  MakespanStatus status = MakespanStatus::kBestFound;  // of the plan, when there is one

  static Stop plan(StopReason reason, std::string text, MakespanStatus status) {
    return {Outcome::kPlan, reason, std::move(text), status};
  }
  static Stop no_plan(StopReason reason, std::string text) { return {Outcome::kNoPlan, reason, std::move(text)}; }
  static Stop unsolvable(std::string text) { return {Outcome::kUnsolvable, StopReason::kProvenUnsolvable, std::move(text)}; }
  static Stop rejected(std::string text) { return {Outcome::kRejectedPlan, StopReason::kPlanRejected, std::move(text)}; }
};

}  // namespace dartplan::solve
