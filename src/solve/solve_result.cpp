#include "dartplan/solve/solve_result.hpp"

namespace dartplan::solve {

const char* to_string(MakespanStatus status) {
  switch (status) {
    case MakespanStatus::kOptimal: return "optimal";
    case MakespanStatus::kOptimalForHorizon: return "optimal for horizon";
    case MakespanStatus::kBestFound: return "best found";
  }
  return "?";
}

const char* to_string(StopReason reason) {
  switch (reason) {
    case StopReason::kGoalHoldsInitially: return "goal holds initially";
    case StopReason::kMeetsLowerBound: return "meets lower bound";
    case StopReason::kNoShorterAtHorizon: return "no shorter plan at the horizon";
    case StopReason::kNoPlanAtHorizon: return "no plan at the horizon";
    case StopReason::kHorizonLimit: return "horizon limit";
    case StopReason::kTimeLimit: return "time limit";
    case StopReason::kInterrupted: return "interrupted";
    case StopReason::kMemoryLimit: return "memory limit";
    case StopReason::kSolverGaveUp: return "solver gave up";
    case StopReason::kProvenUnsolvable: return "proven unsolvable";
    case StopReason::kPlanRejected: return "plan rejected";
    case StopReason::kNoEncoding: return "no encoding";
  }
  return "?";
}

}  // namespace dartplan::solve

namespace dartplan::solve {

std::string NamedFact::text() const {
  std::string out = "(" + predicate;
  for (const std::string& a : args) out += " " + a;
  return out + ")";
}

}  // namespace dartplan::solve
