#pragma once

// Large-neighbourhood search with Z3: from the best plan so far, a few goal groups around the one
// that finishes last are freed, everything else stays as it is (fixed executions, constants in
// the formula, so it is small), and Z3 is asked, under a short limit per call, for a plan of the
// freed part that lowers the makespan. Each improvement is validated and becomes the incumbent.
// The neighbourhood grows when calls prove there is nothing better in it and shrinks when they
// time out, as MAPF-LNS does.

#include <z3++.h>

#include <cstdint>
#include <random>
#include <set>
#include <string>

#include "../deadline.hpp"
#include "../incumbent.hpp"
#include "dartplan/encodings/registry.hpp"
#include "dartplan/ground/ground_task.hpp"
#include "dartplan/solve/solve_observer.hpp"
#include "dartplan/solve/solve_options.hpp"
#include "../smt/solver_session.hpp"
#include "neighbourhoods.hpp"

namespace dartplan::solve {

class LargeNeighbourhoodSearch {
 public:
  LargeNeighbourhoodSearch(const ground::GroundTask& task, const SolveOptions& options, z3::context& context,
                           const Deadline& deadline, Incumbent& incumbent, SolveObserver& observer,
                           encodings::EncodingOptions base);

  // Whether it can work on this task: an encoding that holds executions fixed takes it, and the
  // goal falls into groups by object.
  bool applicable() const;
  // Improves until `until` (seconds on the deadline's clock); a Stop only for a plan that fails
  // validation.
  std::optional<Stop> run(double until);

 private:
  enum class Result { kImproved, kNoBetter, kUnknown, kOutOfMemory };
  static Result unknown(const SolverSession& session);
  // One neighbourhood, within `seconds`.
  Result improve(const std::set<std::size_t>& neighbourhood, double seconds, std::optional<Stop>& rejected);
  const TimedPlan& best() const;
  std::string describe(const std::set<std::size_t>& neighbourhood) const;

  const ground::GroundTask& task_;
  const SolveOptions& options_;
  z3::context& context_;
  const Deadline& deadline_;
  Incumbent& incumbent_;
  SolveObserver& observer_;
  encodings::EncodingOptions base_;
  Neighbourhoods neighbourhoods_;
  const encodings::EncodingInfo* encoding_ = nullptr;  // the first registered that fixes executions
  std::mt19937_64 random_{1};
};

}  // namespace dartplan::solve
