#pragma once

// What the planner reports as it goes (the CLI prints it on stderr), and how it checks plans.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "dartplan/encodings/encoding.hpp"
#include "dartplan/solve/solve_result.hpp"
#include "dartplan/solve/timed_plan.hpp"

namespace dartplan::solve {

class SolveObserver {
 public:
  virtual ~SolveObserver() = default;
  // The lower bound proven before any search, and which bound gives it.
  virtual void on_bound(std::int64_t /*lower_bound*/, const std::string& /*source*/) {}
  virtual void on_start(std::optional<std::int64_t> /*lower_bound*/, std::size_t /*first_horizon*/) {}
  virtual void on_encoded(std::size_t /*horizon*/, const encodings::EncodingSize& /*size*/, double /*seconds*/) {}
  virtual void on_check(std::size_t /*horizon*/, std::optional<std::int64_t> /*bound*/, const std::string& /*result*/,
                        const encodings::EncodingSize& /*size*/, double /*seconds*/) {}
  // A validated plan: the solver's at `horizon` steps, or (horizon 0) one a search found
  // (`found_by` names it).
  virtual void on_plan(const TimedPlan& /*plan*/, std::size_t /*horizon*/, const std::string& /*found_by*/) {}
  // A check of large-neighbourhood search: the groups' objects it freed, the makespan asked for.
  virtual void on_neighbourhood(const std::string& /*neighbourhood*/, std::int64_t /*bound*/,
                                const std::string& /*result*/, double /*seconds*/) {}
  // The searches stopped at their time cap before their work budget was spent, `seconds` into
  // the run.
  virtual void on_search_capped(double /*seconds*/) {}
  // `encoding` takes over from the one asked for, because of `why` (the default cannot express
  // the task; no plan to start from).
  virtual void on_encoding_fallback(const std::string& /*encoding*/, const std::string& /*why*/) {}
  // Classes of interchangeable objects the encoding orders by first use (names, each class).
  // The whole task's first horizon in `encoding` gets `seconds` before large-neighbourhood search,
  // and again after it where it found better; `floor`: what the tries before proved (no plan at
  // that horizon below it).
  virtual void on_probe(const std::string& /*encoding*/, double /*seconds*/, std::optional<std::int64_t> /*floor*/) {}
  virtual void on_interchangeable(const std::vector<std::vector<std::string>>& /*classes*/) {}
  virtual void on_parts(std::size_t /*parts*/) {}
  virtual void on_part(std::size_t /*index*/, std::size_t /*parts*/, const SolveResult& /*result*/) {}
};

// Checks a plan as printed; returns an empty string if valid, else what is wrong.
using PlanChecker = std::function<std::string(const TimedPlan&)>;

}  // namespace dartplan::solve
