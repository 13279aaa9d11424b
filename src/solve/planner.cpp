#include "dartplan/solve/planner.hpp"

#include <algorithm>
#include <optional>
#include <string>
#include <string_view>

#include "dartplan/core/alarm.hpp"
#include "dartplan/encodings/registry.hpp"
#include "dartplan/solve/bound_prover.hpp"
#include "deadline.hpp"
#include "improve/large_neighbourhood_search.hpp"
#include "incumbent.hpp"
#include "proofs/certificate_writer.hpp"
#include "proofs/unsolvability_prover.hpp"
#include "search_seed.hpp"
#include "smt/horizon_loop.hpp"
#include "smt/solver_session.hpp"
#include "smt/whole_task_probe.hpp"

namespace dartplan::solve {

namespace {

// After large-neighbourhood search found better, the whole task's probe gets this share of the
// time left, the horizon loop the rest (on routes of passing loops the loop's formula is too
// large to decide anything; elsewhere it may be the one that finds a plan).
constexpr double kProbeAgainShare = 0.5;

// The job-shop bound's bisection: checks well below the relaxation's optimum take milliseconds,
// those near it seconds (8 x 8 routes); where the clock stops it, the bound so far is kept. The
// share keeps short limits for the search.
constexpr double kJobShopSeconds = 2;
constexpr double kJobShopShare = 0.05;
constexpr double kLeastSecondsForTimesToEnd = 1;

std::string job_shop_source(const JobShopBound& shop) {
  return "job-shop bound: " + std::to_string(shop.jobs) + " jobs on " + std::to_string(shop.resources) + " resources, " +
         std::to_string(shop.precedences) + " orders within objects" + (shop.exact ? "" : "; bisection cut short");
}

// Whether the empty plan reaches the goal: in the state after every timed literal (the
// validator applies them all), by its literals alone.
bool goal_holds_initially(const ground::GroundTask& task) {
  IdVector<ground::AtomId, bool> state(task.atoms.size(), false);
  for (const ground::AtomId a : task.initial_atoms) state[a] = true;
  for (const ground::TimedInitialLiteral& til : task.timed_literals) state[til.literal.atom] = til.literal.positive;
  return std::any_of(task.goal.begin(), task.goal.end(), [&](const ground::Conjunction& c) {
    return c.numeric.empty() && std::all_of(c.literals.begin(), c.literals.end(),
                                            [&](const ground::Literal& l) { return state[l.atom] == l.positive; });
  });
}

std::int64_t epsilon_in_units(const Rational& epsilon) {
  return std::max<std::int64_t>(1, to_units(epsilon, Rounding::kUp).value_or(1));
}

// The certificate of a relaxation's proof. h² and the temporal relaxation have none of their
// own: a projection may prove the same without durations, within the time left.
std::string certificate_for(const ground::GroundTask& task, const Unsolvable& proof, const Deadline& deadline) {
  if (proof.by == UnsolvableBy::kRelaxedReachability) return proofs::write_relaxation_certificate(proof.explanation);
  if (proof.by == UnsolvableBy::kTemporalRelaxation) return {};
  proofs::ProverLimits limits;
  limits.certificate = true;
  limits.stop = &deadline.interrupt_flag();
  limits.until = deadline.at(deadline.limit());
  const std::optional<proofs::ProjectionProof> projection = proofs::prove_by_projections(task, limits);
  return projection ? projection->certificate : std::string();
}

ProofSummary summary_of(const ground::GroundTask& task, const proofs::ProjectionProof& proof) {
  ProofSummary summary{"projection", {}, {}, {}, proof.states, proof.atoms, proof.actions, proof.missing};
  for (const pddl::ObjectId o : proof.kept) summary.kept.push_back(task.problem->objects[o.index()].name);
  for (const pddl::ObjectId o : proof.dropped) summary.set_aside.push_back(task.problem->objects[o.index()].name);
  for (const ground::Literal& l : proof.goals) {
    const std::string atom = ground::atom_name(task, task.atom(l.atom));
    summary.goals.push_back(l.positive ? atom : "(not " + atom + ")");
  }
  return summary;
}

}  // namespace

z3::context& LazyContext::get() {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (!context_) context_ = std::make_unique<z3::context>();
  return *context_;
}

void LazyContext::interrupt() {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (context_) context_->interrupt();
}

Planner::Planner(const ground::GroundTask& task, SolveOptions options, SolveObserver& observer, PlanChecker checker,
                 std::shared_ptr<LazyContext> context)
    : task_(task), options_(std::move(options)), observer_(observer), checker_(std::move(checker)),
      context_(context ? std::move(context) : std::make_shared<LazyContext>()) {
  configure_z3_process(options_);
}

void Planner::interrupt() {
  interrupted_ = true;
  context_->interrupt();
}

SolveResult Planner::solve() {
  const Deadline deadline(options_.time_limit_seconds, interrupted_);
  Incumbent incumbent(checker_, observer_);
  std::string certificate;  // of the unsolvable answer, when asked for
  std::optional<ProofSummary> summary;
  auto finish = [&](Stop stop) {
    incumbent.stats().seconds = deadline.elapsed();
    SolveResult result = incumbent.finish(std::move(stop));
    if (result.outcome == Outcome::kUnsolvable) {
      result.certificate = std::move(certificate);
      result.proof = std::move(summary);
    }
    return result;
  };
  // A projection's proof stops the rest as an interrupt would; it is looked at first.
  std::optional<proofs::BackgroundProver> prover;
  auto proven = [&]() -> std::optional<Stop> {
    if (!prover) return std::nullopt;
    const std::optional<proofs::ProjectionProof> proof = prover->proof();
    if (!proof) return std::nullopt;
    if (incumbent.solved() || incumbent.seed()) {
      throw std::logic_error("a projection proved no plan exists, but a validated plan was found: " + proof->explanation);
    }
    certificate = proof->certificate;
    summary = summary_of(task_, *proof);
    return Stop::unsolvable(proof->explanation);
  };
  auto or_proof = [&](Stop stop) { return finish(proven().value_or(std::move(stop))); };
  try {
    const std::int64_t epsilon = epsilon_in_units(options_.epsilon);
    const BoundProver prover_of_bounds(task_, epsilon);
    const BoundVerdict bounds = prover_of_bounds.prove();
    if (bounds.unsolvable) {
      if (options_.unsolvability_certificate) certificate = certificate_for(task_, *bounds.unsolvable, deadline);
      summary = ProofSummary{to_string(bounds.unsolvable->by), {}, {}, {}, 0, 0, 0, std::nullopt};
      return finish(Stop::unsolvable(bounds.unsolvable->explanation));
    }
    incumbent.set_lower_bound(bounds.makespan);
    observer_.on_bound(bounds.makespan, bounds.source);
    if (goal_holds_initially(task_)) {
      if (auto problem = incumbent.offer_solved({}, 0, {})) return finish(Stop::rejected(*problem));
      return finish(Stop::plan(StopReason::kGoalHoldsInitially, "the goal holds initially", MakespanStatus::kOptimal));
    }
    if (options_.projection_proofs) {
      proofs::ProverLimits limits;
      limits.certificate = options_.unsolvability_certificate;
      limits.missing_facts = options_.explain_missing_facts;
      prover.emplace(task_, options_.projection_proof_share * options_.time_limit_seconds, limits, [this] {
        interrupted_ = true;
        context_->interrupt();
      });
    }
    // What the encoding cannot express (numeric fluents, say) leaves the search alone: its plan
    // is the answer.
    std::optional<std::string> refused;
    try {
      if (const encodings::EncodingInfo* info = encodings::find_encoding(options_.encoding)) encodings::require_supported(*info, task_);
    } catch (const encodings::UnsupportedTask& error) {
      refused = error.what();
    }
    if (refused && options_.planner_picks_encoding) {
      if (const encodings::EncodingInfo* other =
              encodings::first_encoding_expressing(task_, [](const encodings::EncodingInfo&) { return true; })) {
        observer_.on_encoding_fallback(other->name, "the default cannot take the task: " + *refused);
        options_.encoding = other->name;
        refused.reset();
      }
    }
    if (options_.search_first && !options_.horizon) {
      std::optional<Stop> stop;
      const bool capped = search_seeds(task_, options_, epsilon, deadline.remaining(), interrupted_, [&](SeedSource source, TimedPlan seed) {
        const bool meets = incumbent.meets_lower_bound(seed);
        if (auto problem = incumbent.offer_seed(std::move(seed), source)) {
          stop = Stop::rejected("the plan of the " + std::string(to_string(source)) + ": " + *problem);
          return false;
        }
        if (prover) prover->stop();  // a validated plan: no proof of no plan to look for
        if (meets) {
          incumbent.adopt_seed();
          stop = Stop::plan(StopReason::kMeetsLowerBound, "the " + std::string(to_string(source)) + "'s plan meets the lower bound",
                            MakespanStatus::kOptimal);
        }
        return !stop;
      });
      if (auto proof = proven()) return finish(std::move(*proof));
      if (capped) observer_.on_search_capped(deadline.elapsed());
      if (stop) return finish(std::move(*stop));
      // A plan above the bound: trains that meet on single track wait for each other on every
      // segment of their lines at once, which the job-shop bound sees (a share of the time left).
      if (const std::optional<TimedPlan>& best = incumbent.best()) {
        const double seconds = std::min(kJobShopSeconds, kJobShopShare * deadline.remaining());
        if (const std::optional<JobShopBound> shop = prover_of_bounds.job_shop(bounds, best->makespan, seconds)) {
          incumbent.set_lower_bound(shop->makespan);
          observer_.on_bound(shop->makespan, job_shop_source(*shop));
          if (incumbent.meets_lower_bound(*best)) {
            incumbent.adopt_seed();
            return finish(Stop::plan(StopReason::kMeetsLowerBound, "the plan meets the job-shop bound", MakespanStatus::kOptimal));
          }
        }
      }
      if (refused && incumbent.seed()) {
        incumbent.adopt_seed();
        return finish(Stop::plan(StopReason::kNoEncoding, "the search's plan; " + *refused, MakespanStatus::kBestFound));
      }
    }
    if (refused) throw encodings::UnsupportedTask(*refused);
    // With no plan to start from (the search found none, or did not run), the default's horizon
    // loop is the causal encoding's: without the search, on the first instance of each of the
    // 27 IPC temporal domains (20 s), it plans 17 where the parallel encoding plans 15, shorter
    // on 6 of the 15 and longer on none.
    if (options_.planner_picks_encoding && !options_.horizon && !incumbent.best()) {
      const encodings::EncodingInfo* whole = whole_task_encoding(task_);
      if (whole != nullptr && whole->name != options_.encoding) {
        observer_.on_encoding_fallback(whole->name, "no plan to start from");
        options_.encoding = whole->name;
      }
    }
    // Z3 does not always look at its timeout (a large formula's first check overran a 60 s limit
    // by 90 s): at the limit an alarm interrupts it.
    z3::context& context = context_->get();
    const Alarm alarm(std::max(0.0, deadline.remaining()), [this] { context_->interrupt(); });
    encodings::EncodingOptions encoding_options;
    encoding_options.epsilon_units = epsilon;
    encoding_options.earliest = bounds.earliest;
    // Not where too little time is left for an encoding to use it (it is not interruptible).
    if (deadline.remaining() > kLeastSecondsForTimesToEnd) encoding_options.to_end = prover_of_bounds.times_to_end();
    LargeNeighbourhoodSearch lns(task_, options_, context, deadline, incumbent, observer_, encoding_options);
    const bool neighbourhoods = options_.lns_share > 0 && lns.applicable();
    WholeTaskProbe probe(task_, options_, neighbourhoods, context, deadline, incumbent, observer_, encoding_options);
    if (auto decided = probe.run(options_.proof_probe_share)) return or_proof(*decided);
    HorizonLoop loop(task_, options_, context, deadline, incumbent, observer_, encoding_options);
    if (neighbourhoods) {
      double until = deadline.elapsed() + options_.lns_share * deadline.remaining();
      // Where the loop could not even encode its first horizon in a quarter of the time the
      // neighbourhoods would leave it, they keep that time too (6 x 6 routes: 923 k assertions,
      // 5.4 s of 11 s, 810 MB, and the first check timed out). Not with --encoding named.
      if (options_.planner_picks_encoding && loop.first_horizon_cost().seconds > (deadline.limit() - until) / 4) {
        until = deadline.limit();
      }
      if (auto rejected = lns.run(until)) return or_proof(*rejected);
      // The neighbourhoods' better plan may leave the whole task's probe little to prove.
      if (probe.worth_again()) {
        if (auto decided = probe.run(kProbeAgainShare)) return or_proof(*decided);
      }
    }
    if (auto proof = proven()) return finish(std::move(*proof));
    Stop stop = loop.run();
    // Without a plan, a loop that could not start leaves its time to the prover's share.
    if (prover && loop.did_not_start() && !incumbent.best()) prover->wait(interrupted_);
    return or_proof(std::move(stop));
  } catch (const z3::exception& error) {
    // Z3 out of memory (past --memory-limit) is the memory limit, not a failure.
    if (std::string_view(error.msg()).find("memory") != std::string_view::npos) {
      if (incumbent.solved() || incumbent.seed()) {
        return finish(Stop::plan(StopReason::kMemoryLimit, "memory limit", MakespanStatus::kBestFound));
      }
      return finish(Stop::no_plan(StopReason::kMemoryLimit, "memory limit before a plan was found"));
    }
    // After an interrupt, Z3 calls may fail ("canceled", "no current model"): keep what we have.
    if (!deadline.passed()) throw;
    if (auto proof = proven()) return finish(std::move(*proof));
    if (incumbent.solved()) return finish(Stop::plan(deadline.reason(), deadline.reason_text(), MakespanStatus::kBestFound));
    return finish(Stop::no_plan(deadline.reason(), std::string(deadline.reason_text()) + " before a plan was found"));
  }
}

}  // namespace dartplan::solve
