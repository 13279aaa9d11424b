#include "dartplan/solve/timed_plan.hpp"

#include <cstdlib>

namespace dartplan::solve {

std::string units_text(std::int64_t units) {
  const bool negative = units < 0;
  const std::int64_t magnitude = negative ? -units : units;
  std::string fraction = std::to_string(magnitude % kUnitsPerSecond);
  fraction.insert(0, 3 - fraction.size(), '0');
  return (negative ? "-" : "") + std::to_string(magnitude / kUnitsPerSecond) + "." + fraction;
}

std::string plan_text(const ground::GroundTask& task, const TimedPlan& plan) {
  std::string text;
  for (const TimedStep& step : plan.steps) {
    const ground::GroundAction& action = task.action(step.action);
    text += units_text(step.start) + ": " + ground::action_name(task, action);
    if (action.durative) text += " [" + units_text(step.duration) + "]";
    text += "\n";
  }
  return text;
}

}  // namespace dartplan::solve
