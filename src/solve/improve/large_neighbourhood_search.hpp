#pragma once

// Large-neighbourhood search: from the current plan, a few goal groups (trains) around the one
// that finishes last are freed and everything else stays as it is. Two ways to fill the hole:
// cheap repairs by prioritized planning (the freed groups planned again one after another
// around the rest, in random order, as MAPF-LNS does), kept when they lower the makespan or,
// at the same makespan, the sum of the groups' finishing times; and Z3 (the rest as fixed
// executions, constants in the formula, so it is small), asked under a short limit per call for
// a plan of the freed part that lowers the makespan or ends earlier. Every plan kept is
// validated. The Z3 neighbourhood grows when calls prove there is nothing a step better in it
// (1/64 of the gap to the bound) and shrinks when they time out.

#include <z3++.h>

#include <cstdint>
#include <optional>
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
#include "../search/goal_groups.hpp"
#include "../search/interleaved_planner.hpp"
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
  // One neighbourhood by Z3, within `seconds`.
  Result improve(const std::set<std::size_t>& neighbourhood, double seconds, std::optional<Stop>& rejected);
  // The plan's steps into the freed (the neighbourhood's, for the warm start) and the fixed
  // (into `options`, with the actions the freed part may use), and where each part ends.
  void split(const TimedPlan& plan, const std::set<std::size_t>& neighbourhood, encodings::EncodingOptions& options,
             std::vector<encodings::PlannedAction>& freed, std::int64_t& fixed_end, std::int64_t& freed_end) const;
  // One neighbourhood by prioritized planning.
  Result repair(const std::set<std::size_t>& neighbourhood, std::optional<Stop>& rejected);
  // Repairs until `stall` in a row keep nothing.
  std::optional<Stop> repair_until_stalled(std::size_t stall, double until);
  // Makes `plan` the current plan if it validates; the incumbent keeps it if shorter.
  std::optional<Stop> adopt(TimedPlan plan, const std::string& what, SeedSource source);
  void set_current(TimedPlan plan);
  // The makespan, then the sum of the groups' finishing times: what a repair must lower.
  std::pair<std::int64_t, std::int64_t> score(const TimedPlan& plan) const;
  std::string describe(const std::vector<std::size_t>& groups) const;

  const ground::GroundTask& task_;
  const SolveOptions& options_;
  z3::context& context_;
  const Deadline& deadline_;
  Incumbent& incumbent_;
  SolveObserver& observer_;
  encodings::EncodingOptions base_;
  Neighbourhoods neighbourhoods_;
  std::optional<search::WeaveBasis> weave_basis_;  // the repairs', set up at the first
  TimedPlan current_;
  std::pair<std::int64_t, std::int64_t> current_score_;  // score(current_)
  const encodings::EncodingInfo* encoding_ = nullptr;  // the first registered that fixes executions
  std::mt19937_64 random_{1};
};

}  // namespace dartplan::solve
