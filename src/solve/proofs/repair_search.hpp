#pragma once

// Why a projection has no plan, as facts that are missing: a smallest set found of static facts
// (ones no action changes) which, true at the start, would let the kept objects reach their
// goals in the same projection. Railway: the broad gauge a meter-only siding lacks, the
// track-clear a blocked segment lacks.
//
// Candidates are facts one argument away from a fact that holds, (track-gauge p5 p2 broad)
// beside (track-gauge p5 p2 meter), that some action of a kept object needs as its only missing
// static condition. With all of them true the projection must reach its goal, or no repair is
// reported; then each is left out in turn and kept only where the goal is lost without it
// (deletion-based), so every fact reported is needed given the others.

#include <optional>

#include "dartplan/ground/ground_task.hpp"
#include "dartplan/solve/projection_proof.hpp"

namespace dartplan::solve::proofs {

std::optional<MissingFacts> find_missing_facts(const ground::GroundTask& task, const ProjectionProof& proof, const ProverLimits& limits);

}  // namespace dartplan::solve::proofs
