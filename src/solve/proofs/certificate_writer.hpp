#pragma once

// The text of an unsolvability certificate (the format: src/validate/certificate_checker.hpp):
// what a projection's proof rests on, for `dartplan check-proof` to re-check without this code.

#include <string>
#include <vector>

#include "dartplan/ground/ground_task.hpp"
#include "snap_projection.hpp"
#include "snap_reachability.hpp"

namespace dartplan::solve::proofs {

// The projection's abstraction (the atoms and running actions it tracks, the exclusive groups
// and stand-ins the dropped actions are accounted by) and every state it reaches.
std::string write_certificate(const ground::GroundTask& task, const ProjectedTask& projection,
                              const std::vector<SnapState>& reached, const std::string& explanation);

// Where the grounding's relaxed reachability already leaves no goal: nothing tracked, one state.
std::string write_relaxation_certificate(const std::string& explanation);

}  // namespace dartplan::solve::proofs
