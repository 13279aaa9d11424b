#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dartplan/pddl/domain.hpp"
#include "dartplan/pddl/problem.hpp"
#include "dartplan/core/rational.hpp"
#include "dartplan/validate/plan.hpp"

namespace dartplan::validate {

struct ValidatorOptions {
  // Interfering happenings must be at least this far apart (PDDL 2.1 epsilon-separation).
  Rational epsilon{1, 1000};
  // A duration is accepted when it differs from the required one by strictly less than this,
  // as VAL does with `Validate -t 0.001`.
  Rational tolerance{1, 1000};
  // Evaluate and compare durations in IEEE double arithmetic, as VAL does, instead of exactly.
  // On the tolerance boundary (a duration exactly `tolerance` off) VAL's verdict then depends
  // on how the required duration rounds; this reproduces it.
  bool float_durations = false;
  bool trace = false;  // record the state changes of every happening
};

enum class Failure {
  kNone,
  kPrecondition,   // a condition of a happening is false when it happens
  kInvariant,      // an over-all condition breaks inside an action's interval
  kInterference,   // two interfering happenings are simultaneous or closer than epsilon
  kDuration,       // a duration violates the action's duration constraint, or is not positive
  kNumeric,        // a numeric expression has no value (unset fluent, division by zero)
  kGoal,           // the goal does not hold at the end
};

const char* to_string(Failure failure);

struct ValidationReport {
  bool valid() const { return failure == Failure::kNone; }

  Failure failure = Failure::kNone;
  std::string explanation;        // what went wrong, in domain words; empty when valid
  std::optional<Rational> time;   // when it went wrong
  Rational makespan;              // the time of the last happening
  std::size_t actions = 0;
  std::optional<Rational> metric;  // the problem's metric in the final state, when it has one
  std::vector<std::string> trace;  // with ValidatorOptions::trace
};

// Checks a plan against PDDL 2.1 semantics with epsilon-separation; see src/validate/README.md.
// Throws UnsupportedFeature for what it cannot judge (derived predicates, continuous effects).
ValidationReport validate_plan(const pddl::Domain& domain, const pddl::Problem& problem,
                               const Plan& plan, const ValidatorOptions& options = {});

}  // namespace dartplan::validate
