#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dartplan/core/time_units.hpp"
#include "dartplan/ground/ground_task.hpp"

namespace dartplan::solve {

// Times are integers in units of core/time_units.hpp.
struct TimedStep {
  ground::ActionId action;
  std::int64_t start = 0;
  std::int64_t duration = 0;  // 0 for an instantaneous action
};

// Steps sorted by start time (then by name), as printed.
struct TimedPlan {
  std::vector<TimedStep> steps;
  std::int64_t makespan = 0;
};

// The plan in IPC format: `0.000: (drive-train t1 a b broad) [60.000]`, one step per line.
std::string plan_text(const ground::GroundTask& task, const TimedPlan& plan);

}  // namespace dartplan::solve
