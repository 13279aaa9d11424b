// How the AST's enums are written in PDDL.

#include "dartplan/pddl/condition.hpp"
#include "dartplan/pddl/effect.hpp"
#include "dartplan/pddl/expression.hpp"

namespace dartplan::pddl {

const char* to_string(Comparison comparison) {
  switch (comparison) {
    case Comparison::kLess: return "<";
    case Comparison::kLessEqual: return "<=";
    case Comparison::kEqual: return "=";
    case Comparison::kGreaterEqual: return ">=";
    case Comparison::kGreater: return ">";
  }
  return "?";
}

const char* to_string(NumericExpr::Kind kind) {
  switch (kind) {
    case NumericExpr::Kind::kNumber: return "number";
    case NumericExpr::Kind::kFluent: return "fluent";
    case NumericExpr::Kind::kDuration: return "?duration";
    case NumericExpr::Kind::kTotalTime: return "total-time";
    case NumericExpr::Kind::kContinuousTime: return "#t";
    case NumericExpr::Kind::kAdd: return "+";
    case NumericExpr::Kind::kSubtract: return "-";
    case NumericExpr::Kind::kMultiply: return "*";
    case NumericExpr::Kind::kDivide: return "/";
    case NumericExpr::Kind::kNegate: return "-";
  }
  return "?";
}

const char* to_string(TimeSpec time) {
  switch (time) {
    case TimeSpec::kAtStart: return "at start";
    case TimeSpec::kOverAll: return "over all";
    case TimeSpec::kAtEnd: return "at end";
  }
  return "?";
}

const char* to_string(AssignOp op) {
  switch (op) {
    case AssignOp::kAssign: return "assign";
    case AssignOp::kIncrease: return "increase";
    case AssignOp::kDecrease: return "decrease";
    case AssignOp::kScaleUp: return "scale-up";
    case AssignOp::kScaleDown: return "scale-down";
  }
  return "?";
}

}  // namespace dartplan::pddl
