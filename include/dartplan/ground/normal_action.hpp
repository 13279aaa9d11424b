#pragma once

// The lifted task after normalisation: every condition a conjunction of literals (negations
// pushed onto atoms, quantifiers expanded over the objects, disjunctions split into variants),
// every effect a flat list, grouped by the conjunction that guards it.

#include <cstdint>
#include <vector>

#include "dartplan/pddl/condition.hpp"
#include "dartplan/pddl/effect.hpp"
#include "dartplan/pddl/expression.hpp"
#include "dartplan/pddl/source.hpp"
#include "dartplan/pddl/term.hpp"

namespace dartplan::ground {

// An atom, an equality of objects or a numeric comparison, possibly negated, at one time point
// of a durative action (kAtStart for an instantaneous action and for goals).
struct NormalLiteral {
  enum class Kind { kAtom, kEquals, kCompare };
  Kind kind = Kind::kAtom;
  bool positive = true;
  pddl::TimeSpec time = pddl::TimeSpec::kAtStart;
  pddl::Atom atom;                       // kAtom
  pddl::Term lhs, rhs;                   // kEquals
  pddl::Comparison comparison = pddl::Comparison::kEqual;  // kCompare (never negated)
  pddl::NumericExpr left, right;         // kCompare
  // Required only where all of these hold: literals of static predicates and equalities, the
  // antecedent of an implication (`(imply (is-blocked ?s ..) (not (occupied ?s)))`), decided
  // once the parameters are bound instead of splitting the condition into two variants.
  std::vector<NormalLiteral> guard;
  pddl::SourceLoc loc;
};

using NormalConjunction = std::vector<NormalLiteral>;

// One add, delete or numeric update at a time point (kAtStart for an instantaneous action).
struct NormalEffect {
  enum class Kind { kAdd, kDelete, kNumeric };
  Kind kind = Kind::kAdd;
  pddl::TimeSpec time = pddl::TimeSpec::kAtStart;
  pddl::Atom atom;            // kAdd, kDelete
  pddl::AssignOp op = pddl::AssignOp::kAssign;
  pddl::FunctionTerm fluent;  // kNumeric
  pddl::NumericExpr value;    // kNumeric
  pddl::SourceLoc loc;
};

// Effects that all happen under the same condition (empty: unconditionally).
struct EffectGroup {
  NormalConjunction condition;
  std::vector<NormalEffect> effects;
};

// One variant of an action schema: one disjunct of its condition, with all its effects.
// Only the schema's parameters stay variables; quantified variables are replaced by objects.
struct NormalAction {
  std::uint32_t schema = 0;
  std::uint32_t variant = 0;
  NormalConjunction condition;
  std::vector<EffectGroup> effects;  // effects[0] is the unconditional group
  // Every atom the schema's condition mentions, at its time, whatever this variant requires: the
  // validator (and VAL) count them all as read, so the ground action reads them too.
  std::vector<NormalLiteral> mentioned;
};

}  // namespace dartplan::ground
