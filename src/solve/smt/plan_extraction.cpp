#include "plan_extraction.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

namespace dartplan::solve {

TimedPlan extract_plan(const ground::GroundTask& task, const z3::model& model, const encodings::Encoding& encoding) {
  std::vector<encodings::ScheduledHappening> schedule = encoding.schedule(model);
  std::stable_sort(schedule.begin(), schedule.end(), [](const auto& a, const auto& b) { return a.step < b.step; });
  TimedPlan plan;
  std::map<ground::ActionId, std::int64_t> open;  // durative action -> start time of its open execution
  auto where = [&](const encodings::ScheduledHappening& s) {
    return ground::action_name(task, task.action(task.happening(s.happening).action)) + " at " + units_text(s.time) +
           " (step " + std::to_string(s.step) + ")";
  };
  for (const encodings::ScheduledHappening& s : schedule) {
    const ground::Happening& h = task.happening(s.happening);
    plan.makespan = std::max(plan.makespan, s.time);
    switch (h.kind) {
      case ground::Happening::Kind::kInstant: plan.steps.push_back({h.action, s.time, 0}); break;
      case ground::Happening::Kind::kStart:
        if (!open.emplace(h.action, s.time).second) {
          throw std::logic_error("the model starts " + where(s) + " while it is running");
        }
        break;
      case ground::Happening::Kind::kEnd: {
        const auto it = open.find(h.action);
        if (it == open.end()) throw std::logic_error("the model ends " + where(s) + " without a start");
        plan.steps.push_back({h.action, it->second, s.time - it->second});
        open.erase(it);
        break;
      }
    }
  }
  if (!open.empty()) {
    throw std::logic_error("the model starts " + ground::action_name(task, task.action(open.begin()->first)) + " at " +
                           units_text(open.begin()->second) + " and never ends it");
  }
  std::sort(plan.steps.begin(), plan.steps.end(), [&](const TimedStep& a, const TimedStep& b) {
    if (a.start != b.start) return a.start < b.start;
    return ground::action_name(task, task.action(a.action)) < ground::action_name(task, task.action(b.action));
  });
  return plan;
}

}  // namespace dartplan::solve
