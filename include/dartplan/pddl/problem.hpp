#pragma once

#include <cstddef>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dartplan/pddl/condition.hpp"
#include "dartplan/pddl/domain.hpp"
#include "dartplan/pddl/expression.hpp"
#include "dartplan/pddl/requirements.hpp"
#include "dartplan/pddl/source.hpp"
#include "dartplan/pddl/term.hpp"

namespace dartplan::pddl {

// `(= (f o1 o2) 3.5)` in :init.
struct NumericInit {
  FunctionTerm fluent;  // object arguments only
  Number value;
  SourceLoc loc;
};

// `(at 10.5 (p a))` or `(at 10.5 (not (p a)))` in :init.
struct TimedLiteral {
  Number time;
  Atom atom;  // object arguments only
  bool positive = true;
  SourceLoc loc;
};

struct Metric {
  bool minimize = true;
  NumericExpr expression;
  SourceLoc loc;
};

// A problem, checked against its domain. Its object table starts with the domain's constants,
// so every ObjectId in the domain means the same object here.
struct Problem {
  std::shared_ptr<const SourceFile> source;
  std::string name;
  std::string domain_name;
  SourceLoc domain_name_loc;
  Requirements requirements;
  std::vector<TypedName> objects;  // domain constants first, then :objects
  std::size_t num_constants = 0;
  std::deque<Atom> init_facts;  // a deque: a million facts grow without a copy of them all
  std::vector<NumericInit> init_values;
  std::vector<TimedLiteral> timed_literals;
  std::vector<TypedName> goal_variables;  // variables quantified in the goal
  Condition goal;
  std::optional<Metric> metric;

  NameIndex<ObjectId> object_index;
};

}  // namespace dartplan::pddl
