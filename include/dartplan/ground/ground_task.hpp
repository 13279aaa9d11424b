#pragma once

// The ground task: what the encoder sees. Atoms and fluents that can change, ground actions
// with their start/end happenings, and indexes from each atom and fluent to the happenings
// that read, add, delete or write it. Static facts and functions are folded away.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "dartplan/ground/usage_index.hpp"
#include "dartplan/pddl/domain.hpp"
#include "dartplan/pddl/ids.hpp"
#include "dartplan/pddl/problem.hpp"
#include "dartplan/core/rational.hpp"

namespace dartplan::ground {

using AtomId = StrongId<struct AtomTag>;
using FluentId = StrongId<struct FluentTag>;
using ActionId = StrongId<struct ActionTag>;
using HappeningId = StrongId<struct HappeningTag>;

// A ground atom of a predicate that some effect or timed literal changes.
struct GroundAtom {
  pddl::PredicateId predicate;
  std::vector<pddl::ObjectId> args;
  std::uint32_t layer = 0;  // first relaxed layer it is reachable in; kUnreachable if never
  static constexpr std::uint32_t kUnreachable = UINT32_MAX;
  bool reachable() const { return layer != kUnreachable; }
};

// A ground term of a function that some numeric effect changes.
struct GroundFluent {
  pddl::FunctionId function;
  std::vector<pddl::ObjectId> args;
  std::optional<Rational> initial;  // nullopt: undefined in the initial state
};

struct Literal {
  AtomId atom;
  bool positive = true;
  auto operator<=>(const Literal&) const = default;
};

// A numeric expression over changing fluents; static parts are folded into constants.
struct GroundExpr {
  enum class Kind { kConstant, kFluent, kDuration, kTotalTime, kAdd, kSubtract, kMultiply, kDivide, kNegate };
  Kind kind = Kind::kConstant;
  Rational constant;
  FluentId fluent;
  std::vector<GroundExpr> args;

  bool is_constant() const { return kind == Kind::kConstant; }
};

struct NumericCondition {
  pddl::Comparison comparison = pddl::Comparison::kEqual;
  GroundExpr lhs;
  GroundExpr rhs;
};

struct NumericEffect {
  pddl::AssignOp op = pddl::AssignOp::kAssign;
  FluentId fluent;
  GroundExpr value;
};

// A conjunction of literals and numeric comparisons.
struct Conjunction {
  std::vector<Literal> literals;
  std::vector<NumericCondition> numeric;
  // Atoms the lifted condition mentions but this grounding does not require (an implication's
  // consequent whose static antecedent is false): still read, for interference, as the validator
  // (and VAL) count every atom a condition mentions.
  std::vector<AtomId> also_read;
  bool empty() const { return literals.empty() && numeric.empty(); }
};

struct EffectList {
  std::vector<AtomId> adds;
  std::vector<AtomId> deletes;
  std::vector<NumericEffect> numeric;
  bool empty() const { return adds.empty() && deletes.empty() && numeric.empty(); }
};

// `(when c e)` of one happening. Its condition is read at the times PDDL 2.1 allows: an
// instantaneous action's at its happening (kAtStart); a durative end effect's at start, over
// all or at end; a durative start effect's at start.
struct ConditionalEffect {
  Conjunction at_start;
  Conjunction over_all;
  Conjunction at_end;
  EffectList effects;
};

// A snap action: the start or end of a durative action, or an instantaneous action.
struct Happening {
  enum class Kind { kInstant, kStart, kEnd };
  ActionId action;
  Kind kind = Kind::kInstant;
  Conjunction condition;
  EffectList effects;
  std::vector<ConditionalEffect> conditional;
  std::uint32_t layer = 0;  // first relaxed layer it can happen in
};

// A duration constraint on fluents the plan changes, `(= ?duration (/ (- 80 (energy r)) 2))`:
// its value is read in the state the action starts in, as PDDL 2.1 says.
struct StateDuration {
  pddl::Comparison comparison = pddl::Comparison::kEqual;
  GroundExpr value;
  pddl::SourceLoc loc;
};

// Bounds on a durative action's duration, exact. Both set and equal for `(= ?duration e)`.
// `lower` and `upper` come from the constraints on static values alone; those in `by_state`
// bound it further in each state it starts in (what holds in every state, as the bounds and
// relaxations need, is then only `lower`, `upper`).
struct DurationBounds {
  std::optional<Rational> lower;  // inclusive; nullopt: any positive duration
  std::optional<Rational> upper;  // inclusive; nullopt: unbounded
  std::vector<StateDuration> by_state;
  bool fixed() const { return lower && upper && *lower == *upper && by_state.empty(); }
  bool depends_on_state() const { return !by_state.empty(); }
};

struct GroundAction {
  std::uint32_t schema = 0;   // index into Domain::actions
  std::uint32_t variant = 0;  // which disjunct of a disjunctive condition (0 if none)
  std::vector<pddl::ObjectId> args;
  bool durative = false;
  HappeningId start;  // the only happening of an instantaneous action
  HappeningId end;    // == start for an instantaneous action
  Conjunction invariant;  // over all
  DurationBounds duration;
};

struct TimedInitialLiteral {
  Rational time;
  Literal literal;
};

struct GroundMetric {
  bool minimize = true;
  GroundExpr expression;  // may use kTotalTime
};

struct GroundTask {
  const pddl::Domain* domain = nullptr;
  const pddl::Problem* problem = nullptr;

  IdVector<AtomId, GroundAtom> atoms;
  IdVector<FluentId, GroundFluent> fluents;
  IdVector<ActionId, GroundAction> actions;
  IdVector<HappeningId, Happening> happenings;

  std::vector<AtomId> initial_atoms;  // true at time 0; every other atom is false
  std::vector<TimedInitialLiteral> timed_literals;
  // The goal as a disjunction of conjunctions; disjuncts that cannot hold are left out, so an
  // empty list means no plan exists (unreachable_goal_atoms says why).
  std::vector<Conjunction> goal;
  std::vector<GroundAtom> unreachable_goal_atoms;  // of the disjuncts left out
  std::optional<GroundMetric> metric;

  // By AtomId: happenings whose conditions read the atom (an action's invariant counts as read
  // by its start and its end), that add it, that delete it (conditional effects included).
  UsageIndex<AtomId, HappeningId> atom_readers;
  UsageIndex<AtomId, HappeningId> atom_adders;
  UsageIndex<AtomId, HappeningId> atom_deleters;
  // By FluentId: happenings that read the fluent (conditions, effect values) and write it.
  UsageIndex<FluentId, HappeningId> fluent_readers;
  UsageIndex<FluentId, HappeningId> fluent_writers;

  const GroundAtom& atom(AtomId id) const { return atoms[id]; }
  const GroundFluent& fluent(FluentId id) const { return fluents[id]; }
  const GroundAction& action(ActionId id) const { return actions[id]; }
  const Happening& happening(HappeningId id) const { return happenings[id]; }
  bool solvable_in_relaxation() const { return !goal.empty(); }
};

// Every condition the task reads: happenings' conditions, their conditional effects' (at start,
// over all, at end), actions' invariants and the goal's disjuncts.
void for_each_condition(const GroundTask& task, const std::function<void(const Conjunction&)>& visit);

// "(train-at t1 a)", "(distance a b)", "(drive-train t1 a b broad)".
std::string atom_name(const GroundTask& task, const GroundAtom& atom);
std::string fluent_name(const GroundTask& task, const GroundFluent& fluent);
std::string action_name(const GroundTask& task, const GroundAction& action);

}  // namespace dartplan::ground
