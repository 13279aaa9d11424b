#pragma once

// The projection prover beside the planner's search (dartplan/solve/projection_proof.hpp).

#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "dartplan/solve/projection_proof.hpp"

namespace dartplan::solve::proofs {

// prove_by_projections on its own thread, beside the planner's search, for at most `seconds`
// (it takes a core from the search and the solver): `on_proof` is called from that thread when
// a projection proves no plan exists (with what `limits` asks for besides: its certificate, its
// missing facts; their stop and until are the prover's own). Stopped once a plan exists (stop())
// and joined on destruction.
class BackgroundProver {
 public:
  BackgroundProver(const ground::GroundTask& task, double seconds, ProverLimits limits, std::function<void()> on_proof);
  ~BackgroundProver();
  BackgroundProver(const BackgroundProver&) = delete;
  BackgroundProver& operator=(const BackgroundProver&) = delete;

  std::optional<ProjectionProof> proof() const;
  // A validated plan exists: there is nothing to prove, and the core is the search's again.
  void stop() { stop_ = true; }
  // Until the prover is done (a proof, or its time share over) or `interrupted` is raised
  // (SIGINT: then it is stopped).
  void wait(const std::atomic<bool>& interrupted);

 private:
  std::atomic<bool> stop_{false};
  std::atomic<bool> done_{false};
  mutable std::mutex mutex_;
  std::optional<ProjectionProof> proof_;
  std::thread thread_;
};

}  // namespace dartplan::solve::proofs
