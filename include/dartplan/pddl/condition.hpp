#pragma once

#include <vector>

#include "dartplan/pddl/expression.hpp"
#include "dartplan/pddl/source.hpp"
#include "dartplan/pddl/term.hpp"

namespace dartplan::pddl {

// When, relative to a durative action, a condition must hold or an effect happens.
enum class TimeSpec { kAtStart, kOverAll, kAtEnd };

const char* to_string(TimeSpec time);

// A goal description of PDDL 2.1. Durative actions wrap their conditions in kTimed nodes; a
// condition is otherwise as written (normalisation comes later, in grounding).
struct Condition {
  enum class Kind {
    kAnd,      // children; an empty `and` (or `()`) is true
    kOr,       // children
    kNot,      // one child
    kImply,    // two children: antecedent, consequent
    kExists,   // variables, one child
    kForall,   // variables, one child
    kAtom,     // atom
    kEquals,   // terms[0] = terms[1], equality of objects
    kCompare,  // comparison over operands[0], operands[1]
    kTimed,    // time, one child
  };
  Kind kind = Kind::kAnd;
  SourceLoc loc;
  Atom atom;
  std::vector<Term> terms;
  Comparison comparison = Comparison::kEqual;
  std::vector<NumericExpr> operands;
  std::vector<VariableId> variables;
  TimeSpec time = TimeSpec::kAtStart;
  std::vector<Condition> children;
};

}  // namespace dartplan::pddl
