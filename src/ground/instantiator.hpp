#pragma once

// Grounds one instance of an action variant under a binding of its parameters: conditions folded
// with the static facts and the initial state, the duration evaluated, effects grounded, atoms
// of changing predicates interned in the fixpoint's atom table. Knows nothing of reachability;
// the fixpoint (reachability.hpp) decides which bindings to instantiate and when.

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "dartplan/ground/ground_task.hpp"
#include "dartplan/ground/grounder.hpp"
#include "dartplan/ground/normal_action.hpp"
#include "expression_grounder.hpp"
#include "join_plan.hpp"
#include "relation_index.hpp"
#include "static_info.hpp"
#include "tuple_table.hpp"

namespace dartplan::ground {

// A ground action as the fixpoint made it, with ids of its atom table.
struct Draft {
  GroundAction action;
  Happening start;  // the only happening of an instantaneous action
  Happening end;
  bool end_reached = false;
  bool partial = false;     // only the start: of an action whose end stage binds more
                            // parameters, or of one that can never end (incomplete)
  bool incomplete = false;
  std::vector<bool> start_conditional_reached;
  std::vector<bool> end_conditional_reached;
};

enum class InstanceMode {
  kWhole,       // the whole action, from its only (start) stage
  kStartOnly,   // its start, for an end stage to complete
  kAfterStart,  // the whole action, from its end stage (its start fired already)
};

class Instantiator {
 public:
  Instantiator(const pddl::Domain& domain, const pddl::Problem& problem, const StaticInfo& statics, TupleTable& atoms,
               const RelationIndex& initial)
      : problem_(problem), statics_(statics), atoms_(atoms), initial_(initial), expressions_(domain, problem, statics) {}

  // The instance, or nullopt if it can never apply or changes nothing (a start-only instance
  // changes nothing itself and is kept). Throws pddl::UnsupportedFeature for durations on
  // changing fluents and start effects with later conditions.
  std::optional<Draft> instantiate(const JoinPlan& plan, std::span<const std::uint32_t> params, InstanceMode mode);

  // Folds one literal under `binding` into `out`. False if it makes `out` unsatisfiable.
  bool fold(const NormalLiteral& literal, std::span<const std::uint32_t> binding,
            const std::optional<Rational>& duration, Conjunction& out);
  ExpressionGrounder& expressions() { return expressions_; }
  const std::vector<GroundingWarning>& warnings() const { return warnings_; }

 private:
  static bool make_plain(ConditionalEffect& c, Happening& own, Happening& start);
  void mention(const JoinPlan& plan, std::span<const std::uint32_t> params, pddl::TimeSpec time, Conjunction& out);
  std::optional<DurationBounds> duration(const JoinPlan& plan, std::span<const std::uint32_t> binding);
  // Sorts a conjunction's literals and drops repeats; false if it holds an atom and its negation.
  static bool tidy(Conjunction& c);
  bool ground_effects(const JoinPlan& plan, std::span<const std::uint32_t> binding,
                      const std::optional<Rational>& duration, pddl::TimeSpec time, Draft& draft);
  AtomId intern(pddl::PredicateId predicate, std::span<const std::uint32_t> args) {
    return AtomId{atoms_.intern(packed(predicate), args)};
  }

  const pddl::Problem& problem_;
  const StaticInfo& statics_;
  TupleTable& atoms_;
  const RelationIndex& initial_;
  ExpressionGrounder expressions_;
  std::vector<GroundingWarning> warnings_;
};

}  // namespace dartplan::ground
