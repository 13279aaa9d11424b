#include "dartplan/solve/timed_plan.hpp"

namespace dartplan::solve {

std::string plan_text(const ground::GroundTask& task, const TimedPlan& plan) {
  if (plan.steps.empty()) return "; empty plan\n";  // an empty file is not a plan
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
