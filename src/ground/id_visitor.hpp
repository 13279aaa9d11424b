#pragma once

#include "dartplan/ground/ground_task.hpp"

namespace dartplan::ground {

// Calls `atom_fn(AtomId&)` and `fluent_fn(FluentId&)` on every id a part of the task holds, so
// one walk serves both collecting the ids in use and renumbering them.
template <class AtomFn, class FluentFn>
struct IdVisitor {
  AtomFn atom_fn;
  FluentFn fluent_fn;

  void operator()(GroundExpr& e) {
    if (e.kind == GroundExpr::Kind::kFluent) fluent_fn(e.fluent);
    for (GroundExpr& arg : e.args) (*this)(arg);
  }
  void operator()(Conjunction& c) {
    for (Literal& l : c.literals) atom_fn(l.atom);
    for (AtomId& a : c.also_read) atom_fn(a);
    for (NumericCondition& n : c.numeric) {
      (*this)(n.lhs);
      (*this)(n.rhs);
    }
  }
  void operator()(EffectList& e) {
    for (AtomId& a : e.adds) atom_fn(a);
    for (AtomId& a : e.deletes) atom_fn(a);
    for (NumericEffect& n : e.numeric) {
      fluent_fn(n.fluent);
      (*this)(n.value);
    }
  }
  void operator()(Happening& h) {
    (*this)(h.condition);
    (*this)(h.effects);
    for (ConditionalEffect& c : h.conditional) {
      (*this)(c.at_start);
      (*this)(c.over_all);
      (*this)(c.at_end);
      (*this)(c.effects);
    }
  }
  void operator()(GroundTask& task) {
    for (GroundAction& a : task.actions) {
      (*this)(a.invariant);
      for (StateDuration& d : a.duration.by_state) (*this)(d.value);
    }
    for (Happening& h : task.happenings) (*this)(h);
    for (AtomId& a : task.initial_atoms) atom_fn(a);
    for (TimedInitialLiteral& til : task.timed_literals) atom_fn(til.literal.atom);
    for (Conjunction& c : task.goal) (*this)(c);
    if (task.metric) (*this)(task.metric->expression);
  }
};
template <class A, class F>
IdVisitor(A, F) -> IdVisitor<A, F>;

}  // namespace dartplan::ground
