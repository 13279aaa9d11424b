#pragma once

// The planner runs on a worker thread while the main thread watches: SIGINT or SIGTERM
// interrupts the planner (which then returns its best plan), and a hard deadline ends the wait
// even if the planner does not return (Z3 4.8's simplex solver can ignore both its timeout and
// an interrupt on large formulas). The main thread alone prints; nothing is printed from
// another thread or from a signal handler.

#include <chrono>
#include <exception>
#include <functional>
#include <optional>

#include "dartplan/solve/solve_result.hpp"
#include "signal_guard.hpp"

namespace dartplan::cli {

struct Watched {
  std::optional<solve::SolveResult> result;  // the planner's answer, if it returned one
  std::exception_ptr failure;                // what it threw instead
  bool abandoned = false;                    // the deadline passed with the planner still busy
  bool signalled = false;                    // a SIGINT or SIGTERM came
};

// `solve` and `interrupt` must own (share) what they use: after an abandonment the worker runs
// on, detached, until the process leaves.
Watched run_watched(std::function<solve::SolveResult()> solve, std::function<void()> interrupt,
                    std::chrono::steady_clock::time_point hard_deadline, SignalGuard& signals);

}  // namespace dartplan::cli
