#pragma once

// What the planner is asked to do, and the tuning constants it works with. The tuning values'
// comments say which measurement chose them; `dartplan solve --help` repeats that.

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dartplan/core/rational.hpp"

namespace dartplan::solve {

struct SolveOptions {
  std::string encoding = "parallel";
  // What `dartplan solve` does unless --encoding is given: where `encoding` cannot express the
  // task (numeric fluents, say), the horizon loop takes the first registered encoding that can;
  // and before large-neighbourhood search or a horizon loop in another encoding, the whole task
  // gets a short try in the encoding that orders interchangeable objects (proof_probe_share).
  bool planner_picks_encoding = false;
  Rational epsilon{1, 1000};
  double time_limit_seconds = 300;
  std::optional<std::size_t> memory_limit_mb;  // Z3's memory high watermark (process-wide, set once)
  std::optional<std::size_t> horizon;          // solve this number of steps only
  std::size_t max_horizon = 100000;
  bool anytime = false;  // after optimal-for-horizon, try longer horizons while time remains
  // Run a quick sequential search before the solver (not with `horizon`): its plan is the answer
  // when it meets the lower bound, a fallback otherwise, and where the encoding can start from
  // a plan (causal) the solver's first model.
  bool search_first = true;
  // Interchangeable objects (ground::ObjectSymmetry) used in order of first use, where the
  // encoding takes that (causal): fewer equivalent plans for the solver to tell apart.
  bool order_interchangeable_objects = true;
  // The sequential search's share of the time limit. It gets at least a quarter of the limit,
  // up to 5 s, and at most 30 s: on routes its plan is often the answer, and its first phase
  // (all goals at once) needs about 2.5 s on 8 loops × 8 trains.
  double search_share = 0.1;
  std::size_t search_max_states = 2'000'000;
  // Beside the search, on a thread of its own: exhaust the snap-action states of projections onto
  // one, two, three goal objects, which proves no plan exists where none reaches its goal.
  // It gets this share of the time limit, then leaves the core to the rest.
  bool projection_proofs = true;
  double projection_proof_share = 0.25;
  // Keep what an unsolvable answer rests on, as a certificate `dartplan check-proof` re-checks
  // (SolveResult::certificate): every state of the projection that proves it.
  bool unsolvability_certificate = false;
  // With a projection's proof, look for the static facts whose absence it rests on (a siding's
  // broad gauge, a blocked segment's track-clear) within the prover's time.
  bool explain_missing_facts = true;
  // No warm start from the search's plan once the formula has more assertions than this:
  // propagating the assumed plan took more than a minute on the 8 × 8 route (217 k assertions)
  // and 14 s at 94 k; the plan is then only the first answer.
  std::size_t warm_start_max_assertions = 150'000;
  // The first check asks for the lower bound itself, with this share of the time limit: where
  // the bound is tight (the published instances) one check proves the plan optimal; where it is
  // loose (routes through passing loops) proving so can cost more than finding a plan.
  double bound_probe_share = 0.1;
  // The share of the time left after the searches that large-neighbourhood search gets, where
  // it applies (an encoding holding executions fixed takes the task, the goal falls into groups
  // by object); 0: none. The horizon loop has the rest.
  double lns_share = 0.8;
  // Where the planner picks encodings, before that search or a horizon loop in another
  // encoding: the whole task's first horizon in an encoding that orders interchangeable objects
  // (causal, which also orders the holders of unary resources) gets this share of the time left;
  // where it decides (the plan optimal for that horizon), that is the answer. Neighbourhoods
  // hold executions fixed and so have neither ordering: on IPC match-cellar 1 they spent 47 s on
  // what the whole task proves in 0.4 s. Not where that formula would be larger than
  // `warm_start_max_assertions` or take more than a quarter of the share to encode. 0: none.
  double proof_probe_share = 0.1;
  std::vector<std::pair<std::string, std::string>> z3_params;  // set on every solver (research)
  std::string dump_smt2;  // if set: write the formula of the last check there, assumptions asserted
  std::size_t threads = 0;  // for independent parts: 0 = one per core
};

}  // namespace dartplan::solve
