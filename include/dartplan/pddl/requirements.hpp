#pragma once

#include <optional>
#include <string_view>
#include <vector>

namespace dartplan::pddl {

// Every requirement flag of PDDL 2.1, plus the later ones real files declare (PDDL 2.2, 3, 3.1).
enum class Requirement {
  kStrips,
  kTyping,
  kNegativePreconditions,
  kDisjunctivePreconditions,
  kEquality,
  kExistentialPreconditions,
  kUniversalPreconditions,
  kQuantifiedPreconditions,
  kConditionalEffects,
  kFluents,
  kAdl,
  kDurativeActions,
  kDurationInequalities,
  kContinuousEffects,
  kNumericFluents,
  kObjectFluents,
  kDerivedPredicates,
  kTimedInitialLiterals,
  kPreferences,
  kConstraints,
  kActionCosts,
  kTime,
};

// The flag's name with its leading colon, e.g. ":durative-actions".
std::string_view to_string(Requirement requirement);
// Parses a lower-cased flag such as ":typing"; nullopt for an unknown flag.
std::optional<Requirement> parse_requirement(std::string_view flag);

// The flags a domain or problem declares, in the order written.
struct Requirements {
  std::vector<Requirement> declared;

  bool has(Requirement requirement) const;
};

}  // namespace dartplan::pddl
