#pragma once

// How each action variant is instantiated by the reachability fixpoint: which of its condition
// atoms are joined (and in which stage), which of them trigger the join when a new atom of
// theirs is reached, and which parameters no atom binds (enumerated over their type). Built
// once, before the fixpoint runs; the fixpoint (reachability.hpp) executes it.

#include <cstdint>
#include <optional>
#include <vector>

#include "dartplan/ground/normal_action.hpp"
#include "dartplan/pddl/domain.hpp"
#include "dartplan/pddl/problem.hpp"
#include "static_info.hpp"

namespace dartplan::ground {

// Where the atoms a join pattern matches come from: static facts, the initial state (atoms of
// changing predicates that no effect can touch), or the atoms reached so far.
enum class AtomSource { kStatic, kInitial, kReached };

// The positive atoms one join stage matches, which of them change (and so trigger the stage
// when a new atom of theirs is reached), and the parameters none of them binds, which the stage
// enumerates over their type.
struct JoinStage {
  std::vector<pddl::Atom> patterns;
  std::vector<AtomSource> sources;        // by pattern
  std::vector<std::uint32_t> triggers;    // indices into patterns
  std::vector<std::uint32_t> enumerated;  // parameters
  bool second = false;                    // the end stage of a two-stage plan
};

// How one variant is instantiated. Its start stage joins the positive start atoms and every
// positive atom that never changes (static, or untouched by any effect). Parameters that only
// the invariant and end atoms mention, and that no part of the start reads or writes, are left
// to an end stage: it joins those atoms with the virtual atom "the start of this variant is
// reachable under these start parameters" (head started_head), so an action whose conditions
// are all `over all` is not enumerated blindly.
struct JoinPlan {
  const NormalAction* action = nullptr;
  const pddl::Action* schema = nullptr;
  std::uint32_t index = 0;
  std::size_t num_params = 0;
  std::vector<std::vector<bool>> allowed;  // by parameter, by object
  JoinStage start;
  std::optional<JoinStage> end;
  std::vector<std::uint32_t> start_params;  // what the start stage binds, in parameter order
  std::uint32_t started_head = 0;
};

// A stage a newly reached atom triggers: the pattern it matches there.
struct JoinTrigger {
  std::uint32_t plan;
  bool end_stage;
  std::uint32_t index;  // into the stage's triggers
};

struct JoinPlans {
  std::vector<JoinPlan> plans;  // by variant
  // By head (predicates, then one virtual "started" head per variant).
  std::vector<std::vector<JoinTrigger>> triggers;
};

JoinPlans plan_joins(const pddl::Domain& domain, const pddl::Problem& problem, const std::vector<NormalAction>& variants,
                     const StaticInfo& statics);

}  // namespace dartplan::ground
