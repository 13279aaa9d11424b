#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "dartplan/ground/ground_task.hpp"
#include "dartplan/pddl/domain.hpp"
#include "dartplan/pddl/problem.hpp"

namespace dartplan::ground {

struct GroundingPhase {
  std::string name;
  double seconds = 0.0;
  std::size_t peak_memory_bytes = 0;  // the process's peak during the phase
};

// Something grounding left out that the user should know about, with how often it happened.
struct GroundingWarning {
  pddl::SourceLoc loc;
  std::string message;
  std::size_t count = 0;
};

// What grounding produced and what it cost, for `dartplan ground --stats`.
struct GroundingStats {
  std::vector<GroundingPhase> phases;
  std::size_t schemas = 0;
  std::size_t variants = 0;             // schemas after splitting disjunctive conditions
  std::size_t static_predicates = 0;
  std::size_t static_functions = 0;
  std::size_t static_facts_folded = 0;  // initial facts of static predicates
  std::size_t instances_made = 0;       // start-reachable ground actions the fixpoint made
  std::size_t dropped_unfinishable = 0; // durative actions whose end is never reachable
  std::size_t dropped_without_effect = 0;
  std::size_t dropped_subsumed = 0;     // variants whose conditions include another variant's
  std::size_t relaxed_layers = 0;       // layers until the fixpoint
  std::vector<std::size_t> actions_per_schema;  // by Domain::actions index
  std::vector<GroundingWarning> warnings;
};

// Grounds `problem` by relaxed reachability into happenings (see reachability.hpp for the
// relaxation). Throws pddl::UnsupportedFeature on what it cannot ground. Ground actions whose
// duration is undefined or not positive are dropped, with a warning in the stats. An unsolvable
// relaxation is not an error: the task's goal is then empty.
GroundTask ground(const pddl::Domain& domain, const pddl::Problem& problem, GroundingStats* stats = nullptr);

}  // namespace dartplan::ground
