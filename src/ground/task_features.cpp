#include "dartplan/ground/task_features.hpp"

#include <algorithm>
#include <optional>

namespace dartplan::ground {

const char* to_string(TaskFeature feature) {
  switch (feature) {
    case TaskFeature::kTimedInitialLiterals: return "timed initial literals";
    case TaskFeature::kNumericFluents: return "numeric fluents";
    case TaskFeature::kConditionalEffects: return "conditional effects";
    case TaskFeature::kConditionalOverAll: return "'over all' conditions of conditional effects";
    case TaskFeature::kStateDurations: return "durations on fluents the plan changes";
  }
  return "?";
}

const std::vector<TaskFeature>& all_task_features() {
  static const std::vector<TaskFeature> kAll{TaskFeature::kTimedInitialLiterals, TaskFeature::kNumericFluents,
                                             TaskFeature::kConditionalEffects, TaskFeature::kConditionalOverAll,
                                             TaskFeature::kStateDurations};
  return kAll;
}

namespace {

bool numeric(const Happening& h) {
  if (!h.condition.numeric.empty() || !h.effects.numeric.empty()) return true;
  return std::any_of(h.conditional.begin(), h.conditional.end(), [](const ConditionalEffect& c) {
    return !c.at_start.numeric.empty() || !c.over_all.numeric.empty() || !c.at_end.numeric.empty() ||
           !c.effects.numeric.empty();
  });
}

}  // namespace

std::vector<FeatureUse> task_features(const GroundTask& task) {
  std::vector<std::optional<std::string>> first(all_task_features().size());
  auto note = [&](TaskFeature f, const auto& where) {
    std::optional<std::string>& slot = first[static_cast<std::size_t>(f)];
    if (!slot) slot = where();
  };
  if (!task.timed_literals.empty()) note(TaskFeature::kTimedInitialLiterals, [] { return "the problem's timed literals"; });
  for (const Conjunction& goal : task.goal) {
    if (!goal.numeric.empty()) note(TaskFeature::kNumericFluents, [] { return "the goal"; });
  }
  for (const GroundAction& action : task.actions) {
    const auto name = [&] { return action_name(task, action); };
    if (!action.invariant.numeric.empty()) note(TaskFeature::kNumericFluents, name);
    if (action.duration.depends_on_state()) {
      note(TaskFeature::kStateDurations, [&] {
        const pddl::SourceLoc& loc = action.duration.by_state.front().loc;
        return name() + (loc.known() ? ", " + loc.file->path + ":" + std::to_string(loc.line) + ":" + std::to_string(loc.col) : "");
      });
    }
    for (const HappeningId id : {action.start, action.end}) {
      const Happening& h = task.happening(id);
      if (numeric(h)) note(TaskFeature::kNumericFluents, name);
      if (!h.conditional.empty()) note(TaskFeature::kConditionalEffects, name);
      for (const ConditionalEffect& c : h.conditional) {
        if (!c.over_all.empty()) note(TaskFeature::kConditionalOverAll, name);
      }
    }
  }
  std::vector<FeatureUse> out;
  for (std::size_t f = 0; f < first.size(); ++f) {
    if (first[f]) out.push_back({all_task_features()[f], *first[f]});
  }
  return out;
}

}  // namespace dartplan::ground
