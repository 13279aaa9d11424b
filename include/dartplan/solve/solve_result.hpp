#pragma once

// What the planner answers: a plan with the status of its makespan, or why there is none, and
// why it stopped.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dartplan/encodings/encoding.hpp"
#include "dartplan/solve/timed_plan.hpp"

namespace dartplan::solve {

enum class MakespanStatus {
  kOptimal,            // equal to the admissible lower bound
  kOptimalForHorizon,  // no shorter makespan within the horizon
  kBestFound,          // the search stopped (time, memory, interrupt) before proving more
};
const char* to_string(MakespanStatus status);

enum class Outcome {
  kPlan,
  kUnsolvable,    // proven: no plan exists
  kNoPlan,        // none found within the limits
  kRejectedPlan,  // a plan failed validation: a bug
};

// Why the planner stopped.
enum class StopReason {
  kGoalHoldsInitially,  // the empty plan is the answer
  kMeetsLowerBound,     // the plan's makespan equals the admissible lower bound
  kNoShorterAtHorizon,  // no shorter plan at the last horizon tried
  kNoPlanAtHorizon,     // a fixed horizon (--horizon) has no plan
  kHorizonLimit,        // SolveOptions::max_horizon reached
  kTimeLimit,
  kInterrupted,
  kMemoryLimit,
  kSolverGaveUp,      // Z3 answered `unknown` for another reason (the result's reason says which)
  kProvenUnsolvable,  // a bound or relaxation proves no plan exists
  kPlanRejected,      // a plan failed validation
  kNoEncoding,        // the search's plan is the answer: the encoding cannot express the task
};
const char* to_string(StopReason reason);

struct SolveStats {
  std::size_t horizon = 0;         // steps of the encoding that gave the best plan; 0: a search did
  std::string found_by;            // with horizon 0: which ("sequential search", "large-neighbourhood search")
  std::size_t proven_horizon = 0;  // the largest horizon at which no shorter plan exists
  encodings::EncodingSize size;
  std::size_t checks = 0;
  double seconds = 0;
};

// A fact by its names: (track-gauge p5 p2 broad).
struct NamedFact {
  std::string predicate;
  std::vector<std::string> args;
  std::string text() const;
};

// Static facts which, true at the start, would give a proof's projection a way to its goal.
struct MissingFacts {
  std::vector<NamedFact> facts;
  bool minimal = true;  // each is needed given the others (false: the search ran out of time)
};

// What an unsolvable answer rests on, for --json and for explanations in a domain's words.
struct ProofSummary {
  std::string by;  // "projection", "relaxed reachability", "temporal relaxation", "h2"
  std::vector<std::string> kept;       // the objects of the projection (trains)
  std::vector<std::string> set_aside;  // the other goal objects
  std::vector<std::string> goals;      // the goal atoms no sequence reaches
  std::uint64_t states = 0;
  std::size_t atoms = 0;
  std::size_t actions = 0;
  std::optional<MissingFacts> missing;
};

struct SolveResult {
  Outcome outcome = Outcome::kNoPlan;
  TimedPlan plan;
  MakespanStatus status = MakespanStatus::kBestFound;
  std::optional<std::int64_t> lower_bound;  // units
  StopReason stop = StopReason::kTimeLimit;
  std::string reason;  // why it stopped, in words (with details: the proof, Z3's reason, the validator's)
  // With SolveOptions::unsolvability_certificate and an unsolvable answer: its certificate, or
  // empty where the proof (temporal h-max, h²) has none.
  std::string certificate;
  std::optional<ProofSummary> proof;  // with an unsolvable answer
  SolveStats stats;
};

}  // namespace dartplan::solve
