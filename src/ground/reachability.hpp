#pragma once

// The relaxed (delete-free) reachability fixpoint that instantiates action schemas.
//
// Atoms become reached in layers: the initial state (and every timed literal's atom) is layer 0.
// A fact popped from the queue triggers, for every join stage it matches (join_plan.hpp), a join
// of that stage's other patterns against the atoms reached so far, taking at each step the
// pattern with the fewest candidates through indexes on argument positions; so a ground action
// is made exactly once (instantiator.hpp), when the last of its start conditions is reached,
// and parameter tuples are never enumerated blindly. Parameters only the invariant and end atoms
// bind are joined in a second stage, triggered by a virtual "started" atom. A durative action's
// end becomes reachable once its start is (one layer later) and its invariant and end
// conditions are reached; a conditional effect once its happening and its condition are. Each
// firing at layer L makes the atoms it adds reachable at layer L + 1. Negative literals and
// numeric conditions on changing fluents are ignored (the relaxation); static ones are decided.
// src/ground/README.md states the relaxation precisely.

#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

#include "dartplan/ground/ground_task.hpp"
#include "dartplan/ground/grounder.hpp"
#include "dartplan/ground/normal_action.hpp"
#include "instantiator.hpp"
#include "join_plan.hpp"
#include "relation_index.hpp"
#include "static_info.hpp"
#include "tuple_table.hpp"

namespace dartplan::ground {

class ReachabilityGrounder {
 public:
  ReachabilityGrounder(const pddl::Domain& domain, const pddl::Problem& problem,
                       const std::vector<NormalAction>& variants, const StaticInfo& statics);
  ReachabilityGrounder(const ReachabilityGrounder&) = delete;
  ReachabilityGrounder& operator=(const ReachabilityGrounder&) = delete;

  void run();

  // Stable storage: drafts are only appended, and a deque never moves them.
  std::deque<Draft>& drafts() { return drafts_; }
  const TupleTable& atom_table() const { return atoms_; }
  std::uint32_t layer(AtomId atom) const { return atom.index() < level_.size() ? level_[atom.index()] : kUndiscovered; }
  bool reached(AtomId atom) const { return atom.index() < popped_.size() && popped_[atom.index()]; }
  ExpressionGrounder& expressions() { return instantiator_.expressions(); }
  const std::vector<GroundingWarning>& warnings() const { return instantiator_.warnings(); }

  // Interns an atom of a changing predicate (for the goal and timed literals).
  AtomId atom(pddl::PredicateId predicate, std::span<const std::uint32_t> args);
  const std::vector<AtomId>& initial_atoms() const { return initial_atoms_; }
  // One more than the highest layer anything was reached in.
  std::size_t num_layers() const { return max_layer_ + 1; }

  // Folds one literal under `binding` into `out`. False if it makes `out` unsatisfiable.
  bool fold(const NormalLiteral& literal, std::span<const std::uint32_t> binding,
            const std::optional<Rational>& duration, Conjunction& out) {
    return instantiator_.fold(literal, binding, duration, out);
  }

 private:
  struct Rule {
    enum class Kind { kEnd, kStartConditional, kEndConditional };
    Kind kind;
    std::uint32_t draft;
    std::uint32_t conditional;  // index into the happening's conditional effects
    std::uint32_t missing;
  };
  struct QueueItem {
    std::uint32_t value;     // an AtomId, or a draft whose start completed
    bool start_done;
    std::uint32_t layer;
  };
  static constexpr std::uint32_t kUnbound = UINT32_MAX;
  static constexpr std::uint32_t kUndiscovered = GroundAtom::kUnreachable;

  void seed_initial_state();
  void on_reached(AtomId atom, std::uint32_t layer);
  bool unify(const pddl::Atom& pattern, std::span<const std::uint32_t> fact, const JoinPlan& plan,
             std::vector<std::uint32_t>& binding) const;
  const RelationIndex& relation_of(AtomSource source) const;
  void join(const JoinPlan& plan, const JoinStage& stage, std::vector<std::uint32_t>& order, std::size_t k,
            std::vector<std::uint32_t>& binding, std::uint32_t layer);
  void enumerate(const JoinPlan& plan, const JoinStage& stage, std::size_t k, std::vector<std::uint32_t>& binding,
                 std::uint32_t layer);
  void instantiate(const JoinPlan& plan, const std::vector<std::uint32_t>& binding, InstanceMode mode,
                   std::uint32_t layer);
  void fire_start(const JoinPlan& plan, std::uint32_t draft, std::uint32_t start_layer,
                  std::optional<std::uint32_t> now = std::nullopt);
  void fire(Rule rule, std::uint32_t layer);
  void add_rule(Rule rule, const std::vector<const Conjunction*>& requirements, bool needs_start,
                std::uint32_t layer);
  void discover(AtomId atom, std::uint32_t layer);
  void discover_all(const EffectList& effects, std::uint32_t layer);
  std::uint32_t intern(std::uint32_t predicate, std::span<const std::uint32_t> args);
  // Per-atom state for the atoms interned since (by the instantiator, too).
  void grow();

  const pddl::Problem& problem_;
  const std::vector<NormalAction>& variants_;
  const StaticInfo& statics_;
  JoinPlans joins_;

  TupleTable atoms_;  // atoms of changing predicates
  RelationIndex reached_{atoms_};
  RelationIndex initial_{atoms_};  // the initial state's atoms
  Instantiator instantiator_;
  std::vector<std::uint32_t> level_;
  std::vector<bool> popped_;
  std::vector<std::vector<std::uint32_t>> waiting_;  // by atom: rules it is missing for
  std::vector<AtomId> initial_atoms_;
  std::deque<QueueItem> queue_;
  std::uint32_t max_layer_ = 0;

  TupleTable made_;  // (variant, parameter values) of every instance made
  std::deque<Draft> drafts_;
  std::vector<Rule> rules_;
  std::vector<std::uint32_t> args_;   // scratch for one membership test in join()
  std::vector<std::uint32_t> order_;  // scratch: the join order of the current trigger
  std::vector<std::uint32_t> end_rule_;  // by draft
};

}  // namespace dartplan::ground
