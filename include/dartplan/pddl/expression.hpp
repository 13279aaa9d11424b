#pragma once

#include <string>
#include <vector>

#include "dartplan/pddl/source.hpp"
#include "dartplan/core/rational.hpp"
#include "dartplan/pddl/term.hpp"

namespace dartplan::pddl {

// A numeric literal as written (so later stages can read it exactly) and as a double.
struct Number {
  std::string text;
  double value = 0.0;

  // The exact value of the decimal text (the parser only accepts decimals).
  Rational exact() const { return *Rational::parse_decimal(text); }
};

// A numeric expression of PDDL 2.1: numbers, fluents, ?duration, #t, total-time, arithmetic.
struct NumericExpr {
  enum class Kind {
    kNumber,
    kFluent,
    kDuration,        // ?duration
    kTotalTime,       // total-time, in a metric
    kContinuousTime,  // #t, in a continuous effect
    kAdd,             // n-ary
    kSubtract,        // binary
    kMultiply,        // n-ary
    kDivide,          // binary
    kNegate,          // unary minus
  };
  Kind kind = Kind::kNumber;
  Number number;               // kNumber
  FunctionTerm fluent;         // kFluent
  std::vector<NumericExpr> args;  // operators
  SourceLoc loc;
};

enum class Comparison { kLess, kLessEqual, kEqual, kGreaterEqual, kGreater };

const char* to_string(Comparison comparison);
const char* to_string(NumericExpr::Kind kind);

}  // namespace dartplan::pddl
