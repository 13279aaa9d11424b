#pragma once

// Proofs that no plan exists beyond what the relaxations see: the snap-action state space of
// projections onto one, two or three goal objects (a goal object: the first argument of goal
// atoms, a train), the other goal objects set aside, explored to the end. Cheapest first: the
// smaller atom scope over single objects, pairs, triples, then all atoms.
// src/solve/proofs/snap_projection.hpp says why each projection is a relaxation.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dartplan/ground/ground_task.hpp"
#include "dartplan/solve/solve_result.hpp"

namespace dartplan::solve::proofs {

// Which atoms to keep of the objects kept.
enum class AtomScope {
  kAll,
  // Only atoms some action naming a kept object writes (a train's position and the points and
  // segments it holds, not turnouts or blockages nobody's own actions change): smaller.
  kWrittenByKept,
};

struct ProjectionProof {
  std::vector<pddl::ObjectId> kept;
  std::vector<pddl::ObjectId> dropped;
  std::vector<ground::Literal> goals;  // the kept objects' goals that no sequence reaches
  AtomScope scope = AtomScope::kAll;
  std::size_t atoms = 0;         // of the projection
  std::size_t actions = 0;       // of the projection
  std::uint64_t states = 0;      // all of its reachable states
  std::string explanation;       // in the task's words
  std::string certificate;       // with ProverLimits::certificate: for `dartplan check-proof`
  std::optional<MissingFacts> missing;  // with ProverLimits::missing_facts, where found
};

struct ProverLimits {
  std::size_t max_objects = 3;                  // per projection
  std::uint64_t max_states = 2'000'000;         // per projection
  bool certificate = false;                     // write the proof's certificate (all its states)
  bool missing_facts = false;                   // look for the facts whose absence it rests on
  const std::atomic<bool>* stop = nullptr;
  std::chrono::steady_clock::time_point until = std::chrono::steady_clock::time_point::max();
};

// The first projection whose goal no snap sequence reaches, or nullopt when none of those tried
// proves anything (all tried, or stopped).
std::optional<ProjectionProof> prove_by_projections(const ground::GroundTask& task, const ProverLimits& limits);

}  // namespace dartplan::solve::proofs
