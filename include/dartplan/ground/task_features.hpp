#pragma once

// The PDDL constructs a ground task still contains after grounding and simplification, for the
// encodings and the search to say by name what they cannot take.

#include <string>
#include <vector>

#include "dartplan/ground/ground_task.hpp"

namespace dartplan::ground {

enum class TaskFeature {
  kDurationInequalities,  // an action whose duration may lie anywhere between two bounds
  kTimedInitialLiterals,
  kNumericFluents,  // a numeric condition or effect on a fluent some effect changes
  kConditionalEffects,
  kConditionalOverAll,   // `over all` conditions of a conditional effect
  kStateDurations,       // a duration read from fluents the plan changes
  kRequiredConcurrency,  // an action needs an atom that only holds while another action runs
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

// What a part of the planner (an encoding, the search) declares it takes: a feature, how where
// that needs saying ("shortest duration"), and whether only some uses of it are taken.
struct FeatureSupport {
  TaskFeature feature;
  std::string how;
  bool partly = false;
};

// What the grounder compiles away for every part of the planner, as one phrase.
const char* constructs_compiled_away();

}  // namespace dartplan::ground
