#include "solver_session.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <string>
#include <mutex>

#include "z3_parameter_setting.hpp"

namespace dartplan::solve {

void configure_z3_process(const SolveOptions& options) {
  static std::once_flag once;
  std::call_once(once, [&] {
    // The high watermark makes Z3 give up (unknown) when it is reached; memory_max_size would
    // make it throw from deep inside, which crashes Z3 4.8. It is in bytes, an unsigned int:
    // above 4 GB only the process's address-space limit (the CLI's) holds.
    constexpr std::uint64_t kMiB = 1024 * 1024;
    constexpr std::uint64_t kMostBytes = std::numeric_limits<unsigned>::max();
    if (options.memory_limit_mb && *options.memory_limit_mb <= (kMostBytes + 1) / kMiB) {
      const std::uint64_t bytes = std::min<std::uint64_t>(*options.memory_limit_mb * kMiB, kMostBytes);
      z3::set_param("memory_high_watermark", std::to_string(bytes).c_str());
    }
  });
}

SolverSession::SolverSession(z3::context& context, const SolveOptions& options, const Deadline& deadline,
                             std::size_t& checks)
    : context_(context), options_(options), deadline_(deadline), solver_(context, z3::solver::simple()), params_(context),
      checks_(checks) {
  // Z3's older simplex solver is about twice as fast as the default on these difference
  // constraints (measured on p100). On the causal encoding's largest formulas it can ignore its
  // timeout and interrupts (the CLI enforces the time limit then). The difference-logic solver
  // keeps to them, but it answered `incomplete` on the step encodings and returned a model
  // violating the goal constraints on the causal one (IPC turn-and-open 1, caught by
  // validation), so none of its answers are trusted.
  params_.set("arith.solver", 2U);
  // SIGINT is ours (the CLI prints the best plan so far), not Z3's own Ctrl-C handler's.
  params_.set("ctrl_c", false);
  for (const auto& [name, value] : options.z3_params) set_z3_parameter(params_, name, value);
  solver_.set(params_);
}

void SolverSession::set_timeout(double remaining_seconds) {
  // Updating solver parameters is not free (small parts make many quick checks), so the timeout
  // is changed only when it is a second off: a check overruns the time limit by at most that.
  const double remaining_ms = std::clamp(remaining_seconds * 1000.0, 1.0, 4.0e9);
  if (timeout_ms_ != 0 && std::abs(remaining_ms - static_cast<double>(timeout_ms_)) <= 1000.0) return;
  timeout_ms_ = static_cast<unsigned>(remaining_ms);
  params_.set("timeout", timeout_ms_);
  solver_.set(params_);
}

z3::check_result SolverSession::check(const z3::expr_vector& assumptions, double at_most_seconds) {
  // An interrupt between two checks would be lost on Z3's side: the next one is not made.
  if (deadline_.interrupted()) {
    last_unknown_ = "canceled";
    return z3::unknown;
  }
  if (lost_from_) restore_assertions();
  set_timeout(std::min(deadline_.remaining(), at_most_seconds));
  ++checks_;
  z3::expr_vector held = solver_.assertions();
  const z3::check_result r = solver_.check(assumptions);
  if (!options_.dump_smt2.empty()) dump(assumptions);
  last_unknown_ = r == z3::unknown ? solver_.reason_unknown() : std::string();
  // After an `unknown`, Z3 4.8.12's solver is not to be trusted: it has dropped assertions
  // (121929 -> 33052 on a railway twin) and, holding them all, answered sat with a model that
  // fails validation (airport 4: the bound probe timed out, then `horizon 39: sat` on a plan
  // whose goal does not hold, 2 runs of 3; with a new solver: 0 of 3).
  if (r == z3::unknown) lost_from_ = std::move(held);
  return r;
}

void SolverSession::restore_assertions() {
  solver_ = z3::solver(context_, z3::solver::simple());
  timeout_ms_ = 0;  // set again on the new solver
  solver_.set(params_);
  for (const z3::expr& e : *lost_from_) solver_.add(e);
  lost_from_.reset();
}

z3::expr SolverSession::guard(const z3::expr& constraint, const std::string& prefix) {
  const z3::expr literal = context_.bool_const((prefix + "_" + std::to_string(++guards_)).c_str());
  solver_.add(z3::implies(literal, constraint));
  return literal;
}

std::string SolverSession::describe(z3::check_result result) const {
  switch (result) {
    case z3::sat: return "sat";
    case z3::unsat: return "unsat";
    case z3::unknown: break;
  }
  return last_unknown_.empty() ? "unknown" : "unknown (" + last_unknown_ + ")";
}

StopReason SolverSession::unknown_reason() const {
  if (deadline_.interrupted()) return StopReason::kInterrupted;
  if (deadline_.passed() || last_unknown_ == "canceled" || last_unknown_ == "timeout") return StopReason::kTimeLimit;
  if (last_unknown_.find("memory") != std::string::npos || last_unknown_ == "memout") return StopReason::kMemoryLimit;
  return StopReason::kSolverGaveUp;
}

std::string SolverSession::unknown_text() const {
  switch (unknown_reason()) {
    case StopReason::kInterrupted: return "interrupted";
    case StopReason::kTimeLimit: return "time limit";
    case StopReason::kMemoryLimit: return "memory limit (" + last_unknown_ + ")";
    default: break;
  }
  return last_unknown_.empty() ? std::string("the solver gave up") : last_unknown_;
}

void SolverSession::dump(const z3::expr_vector& assumptions) const {
  z3::solver copy(context_);
  for (const z3::expr& e : solver_.assertions()) copy.add(e);
  for (const z3::expr& e : assumptions) copy.add(e);
  std::ofstream(options_.dump_smt2) << copy.to_smt2();
}

}  // namespace dartplan::solve
