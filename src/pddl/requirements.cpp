#include "dartplan/pddl/requirements.hpp"

#include <algorithm>
#include <array>
#include <utility>

namespace dartplan::pddl {

namespace {

constexpr std::array<std::pair<Requirement, std::string_view>, 22> kNames{{
    {Requirement::kStrips, ":strips"},
    {Requirement::kTyping, ":typing"},
    {Requirement::kNegativePreconditions, ":negative-preconditions"},
    {Requirement::kDisjunctivePreconditions, ":disjunctive-preconditions"},
    {Requirement::kEquality, ":equality"},
    {Requirement::kExistentialPreconditions, ":existential-preconditions"},
    {Requirement::kUniversalPreconditions, ":universal-preconditions"},
    {Requirement::kQuantifiedPreconditions, ":quantified-preconditions"},
    {Requirement::kConditionalEffects, ":conditional-effects"},
    {Requirement::kFluents, ":fluents"},
    {Requirement::kAdl, ":adl"},
    {Requirement::kDurativeActions, ":durative-actions"},
    {Requirement::kDurationInequalities, ":duration-inequalities"},
    {Requirement::kContinuousEffects, ":continuous-effects"},
    {Requirement::kNumericFluents, ":numeric-fluents"},
    {Requirement::kObjectFluents, ":object-fluents"},
    {Requirement::kDerivedPredicates, ":derived-predicates"},
    {Requirement::kTimedInitialLiterals, ":timed-initial-literals"},
    {Requirement::kPreferences, ":preferences"},
    {Requirement::kConstraints, ":constraints"},
    {Requirement::kActionCosts, ":action-costs"},
    {Requirement::kTime, ":time"},
}};

}  // namespace

std::string_view to_string(Requirement requirement) {
  for (const auto& [value, name] : kNames) {
    if (value == requirement) return name;
  }
  return "?";
}

std::optional<Requirement> parse_requirement(std::string_view flag) {
  for (const auto& [value, name] : kNames) {
    if (name == flag) return value;
  }
  return std::nullopt;
}

bool Requirements::has(Requirement requirement) const {
  return std::find(declared.begin(), declared.end(), requirement) != declared.end();
}

}  // namespace dartplan::pddl
