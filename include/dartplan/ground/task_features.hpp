#pragma once

// The PDDL constructs a ground task still contains after grounding and simplification, for the
// encodings and the search to say by name what they cannot take.

#include <string>
#include <vector>

#include "dartplan/ground/ground_task.hpp"

namespace dartplan::ground {

enum class TaskFeature {
  kTimedInitialLiterals,
  kNumericFluents,  // a numeric condition or effect on a fluent some effect changes
  kConditionalEffects,
  kConditionalOverAll,  // `over all` conditions of a conditional effect
  kStateDurations,      // a duration read from fluents the plan changes
};

// "timed initial literals", "numeric fluents", ...
const char* to_string(TaskFeature feature);
// Every feature, in the order above.
const std::vector<TaskFeature>& all_task_features();

struct FeatureUse {
  TaskFeature feature;
  std::string where;  // "the problem's timed literals", "the goal", "(mend f1)"
};

// The first use of each feature the task has, in the order above.
std::vector<FeatureUse> task_features(const GroundTask& task);

}  // namespace dartplan::ground
