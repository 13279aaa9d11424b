#pragma once

#include <vector>

#include "dartplan/pddl/condition.hpp"
#include "dartplan/pddl/expression.hpp"
#include "dartplan/pddl/source.hpp"
#include "dartplan/pddl/term.hpp"

namespace dartplan::pddl {

enum class AssignOp { kAssign, kIncrease, kDecrease, kScaleUp, kScaleDown };

const char* to_string(AssignOp op);

// An effect of PDDL 2.1. Durative actions wrap theirs in kTimed nodes (at start / at end);
// continuous effects are kNumeric nodes whose value uses #t, outside any kTimed node.
struct Effect {
  enum class Kind {
    kAnd,      // children
    kAdd,      // atom
    kDelete,   // atom
    kForall,   // variables, one child
    kWhen,     // condition, one child
    kNumeric,  // op fluent value
    kTimed,    // time (kAtStart or kAtEnd), one child
  };
  Kind kind = Kind::kAnd;
  SourceLoc loc;
  Atom atom;
  AssignOp op = AssignOp::kAssign;
  FunctionTerm fluent;
  NumericExpr value;
  std::vector<VariableId> variables;
  Condition condition;
  TimeSpec time = TimeSpec::kAtStart;
  std::vector<Effect> children;
};

}  // namespace dartplan::pddl
