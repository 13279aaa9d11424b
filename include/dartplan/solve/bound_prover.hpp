#pragma once

// The proofs that come before any search: the goal unreachable in the delete relaxation, or once
// durations count (temporal h-max), or two goal atoms no state holds together (temporal h²);
// otherwise an admissible lower bound on the makespan and the earliest time of each happening,
// the best of those bounds and of the one-machine bound over unary resources. See
// lower_bound.hpp for the relaxations.

#include <cstdint>
#include <optional>
#include <string>

#include "dartplan/core/strong_id.hpp"
#include "dartplan/ground/ground_task.hpp"
#include "dartplan/solve/lower_bound.hpp"

namespace dartplan::solve {

// Which relaxation proves that no plan exists.
enum class UnsolvableBy {
  kRelaxedReachability,  // a goal atom is unreachable even ignoring deletes (grounding says so)
  kTemporalRelaxation,   // unreachable once durations and ε-separations count
  kPairs,                // temporal h²: two goal atoms can never hold together
};

// "relaxed reachability", "temporal relaxation", "h2".
const char* to_string(UnsolvableBy by);

struct Unsolvable {
  UnsolvableBy by;
  std::string explanation;  // in the task's words: which atoms, and why
};

struct BoundVerdict {
  std::optional<Unsolvable> unsolvable;
  std::int64_t makespan = 0;                               // units; meaningful without a proof
  IdVector<ground::HappeningId, std::int64_t> earliest;    // units; kNever where it never happens
  std::string source;                                      // which bound gives `makespan`
};

class BoundProver {
 public:
  BoundProver(const ground::GroundTask& task, std::int64_t epsilon_units) : task_(task), epsilon_units_(epsilon_units) {}
  BoundVerdict prove() const;
  // Where a plan of `plan_makespan` is above the verdict's bound: the job-shop bound over the
  // unary resources (lower_bound.hpp) within `seconds`, if it proves more.
  std::optional<JobShopBound> job_shop(const BoundVerdict& verdict, std::int64_t plan_makespan, double seconds) const;
  // times_to_end (lower_bound.hpp) of the task's happenings: for the encodings, computed only
  // where one runs (on the paper suite's VL3 it takes 0.7 s).
  IdVector<ground::HappeningId, std::int64_t> times_to_end() const;

 private:
  void add_resource_bound(const ground::GroundTask& relaxed, BoundVerdict& verdict) const;

  const ground::GroundTask& task_;
  std::int64_t epsilon_units_;
};

}  // namespace dartplan::solve
