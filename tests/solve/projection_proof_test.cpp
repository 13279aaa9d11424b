// Proofs of no plan by projections onto a few goal objects: they find the head-on deadlock the
// relaxations miss, name the trains, and never call a solvable task unsolvable.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <string>

#include "dartplan/ground/grounder.hpp"
#include "dartplan/ground/simplifier.hpp"
#include "dartplan/railway/generator.hpp"
#include "dartplan/railway/pddl_writer.hpp"
#include "dartplan/solve/projection_proof.hpp"
#include "solve/proofs/unsolvability_prover.hpp"
#include "support/pddl_fixtures.hpp"
#include "support/random_routes.hpp"
#include "support/solving.hpp"

namespace dartplan::testing {
namespace {

struct Grounded {
  pddl::Domain domain;
  pddl::Problem problem;
  ground::GroundTask task;
};

std::unique_ptr<Grounded> ground_problem(pddl::Domain domain, const std::string& problem) {
  auto g = std::make_unique<Grounded>();
  g->domain = std::move(domain);
  g->problem = pddl::parse_problem_text(g->domain, problem);
  g->task = ground::simplify(ground::ground(g->domain, g->problem));
  return g;
}

pddl::Domain railway_domain() { return pddl::parse_domain_file(source_dir() + "/domains/railway/domain.pddl"); }

std::string head_on(std::size_t loops, std::size_t trains, bool passable, std::uint64_t seed) {
  railway::Instance instance = railway::generate_route({loops, trains, 1, 1, seed});
  railway::make_head_on(instance, passable);
  railway::add_disruptions(instance, {0, 1, 3, 0}, seed + 500);
  return railway::write_problem(instance);
}

std::vector<std::string> kept_names(const Grounded& g, const solve::proofs::ProjectionProof& proof) {
  std::vector<std::string> names;
  for (const pddl::ObjectId o : proof.kept) names.push_back(g.problem.objects[o.index()].name);
  return names;
}

// Each train alone reaches its goal, so no relaxation sees it; together they cannot pass.
TEST(ProjectionProof, HeadOnBroadTrainsCannotPassAtMeterSidings) {
  for (const auto& [loops, trains] : {std::pair<std::size_t, std::size_t>{2, 2}, {4, 4}, {12, 8}}) {
    const auto g = ground_problem(railway_domain(), head_on(loops, trains, false, loops));
    ASSERT_TRUE(g->task.solvable_in_relaxation());
    const std::optional<solve::proofs::ProjectionProof> proof = solve::proofs::prove_by_projections(g->task, {});
    ASSERT_TRUE(proof) << loops << "x" << trains;
    EXPECT_EQ(kept_names(*g, *proof), (std::vector<std::string>{"t1", "t2"}));
    EXPECT_EQ(proof->dropped.size(), trains - 2);
    EXPECT_NE(proof->explanation.find("t1 and t2 cannot both reach"), std::string::npos) << proof->explanation;
    EXPECT_GT(proof->states, 0U);
  }
}

solve::proofs::ProverLimits soundness_limits(std::size_t max_objects);

// The problem with `facts` true at the start as well.
pddl::Problem with_facts(const pddl::Domain& domain, pddl::Problem problem, const std::vector<solve::NamedFact>& facts) {
  for (const solve::NamedFact& f : facts) {
    pddl::Atom atom;
    atom.predicate = *domain.predicate_index.find(f.predicate);
    for (const std::string& a : f.args) atom.args.push_back(pddl::Term::object(*problem.object_index.find(a)));
    problem.init_facts.push_back(std::move(atom));
  }
  return problem;
}

// The missing facts make the same two trains' projection solvable, and each is needed: with
// any one left out, a projection proves no plan again.
TEST(ProjectionProof, NamesTheFewestMissingFactsThatWouldLetTheTrainsPass) {
  for (const auto& [loops, trains] : {std::pair<std::size_t, std::size_t>{2, 2}, {4, 4}}) {
    const auto g = ground_problem(railway_domain(), head_on(loops, trains, false, loops));
    solve::proofs::ProverLimits limits;
    limits.missing_facts = true;
    const std::optional<solve::proofs::ProjectionProof> proof = solve::proofs::prove_by_projections(g->task, limits);
    ASSERT_TRUE(proof && proof->missing) << loops << "x" << trains;
    const std::vector<solve::NamedFact>& facts = proof->missing->facts;
    EXPECT_TRUE(proof->missing->minimal);
    ASSERT_FALSE(facts.empty());
    EXPECT_TRUE(std::any_of(facts.begin(), facts.end(), [](const solve::NamedFact& f) {
      return f.predicate == "track-gauge" && f.args.back() == "broad";
    })) << proof->explanation;
    EXPECT_NE(proof->explanation.find("they could with"), std::string::npos) << proof->explanation;
    const pddl::Problem repaired = with_facts(g->domain, g->problem, facts);
    EXPECT_FALSE(solve::proofs::prove_by_projections(ground::simplify(ground::ground(g->domain, repaired)), soundness_limits(2)))
        << "the missing facts added, " << loops << "x" << trains;
    for (std::size_t i = 0; i < facts.size(); ++i) {
      std::vector<solve::NamedFact> fewer = facts;
      fewer.erase(fewer.begin() + static_cast<std::ptrdiff_t>(i));
      const pddl::Problem partly = with_facts(g->domain, g->problem, fewer);
      EXPECT_TRUE(solve::proofs::prove_by_projections(ground::simplify(ground::ground(g->domain, partly)), {}))
          << "without " << facts[i].text() << ", " << loops << "x" << trains;
    }
  }
}

TEST(ProjectionProof, ThePlannerAnswersUnsolvableNamingTheTrains) {
  solve::SolveOptions options;
  options.time_limit_seconds = 60;
  const auto s = solve_problem(railway_domain(), head_on(3, 4, false, 7), "", options);
  ASSERT_EQ(s->result.outcome, solve::Outcome::kUnsolvable) << s->result.reason;
  EXPECT_NE(s->result.reason.find("t1 and t2"), std::string::npos) << s->result.reason;
  ASSERT_TRUE(s->result.proof);
  EXPECT_EQ(s->result.proof->by, "projection");
  EXPECT_EQ(s->result.proof->kept, (std::vector<std::string>{"t1", "t2"}));
  EXPECT_EQ(s->result.proof->set_aside, (std::vector<std::string>{"t3", "t4"}));
  ASSERT_TRUE(s->result.proof->missing);
  EXPECT_FALSE(s->result.proof->missing->facts.empty());
}

// The planner waits for the prover where the horizon loop cannot start (its first horizon would
// not fit in the time left: a paper-suite task of 101 k actions), so the prover keeps its share:
// wait() returns once the proof is there.
TEST(ProjectionProof, TheBackgroundProverCanBeWaitedFor) {
  const auto g = ground_problem(railway_domain(), head_on(12, 8, false, 12));
  solve::proofs::BackgroundProver prover(g->task, 60, {}, [] {});
  const std::atomic<bool> interrupted{false};
  prover.wait(interrupted);
  ASSERT_TRUE(prover.proof());
  EXPECT_EQ(prover.proof()->kept.size(), 2U);
}

// ...but not past an interrupt (SIGINT): the prover is stopped before it gets to its proof.
TEST(ProjectionProof, WaitingForTheBackgroundProverEndsAtAnInterrupt) {
  const auto g = ground_problem(railway_domain(), head_on(12, 8, false, 12));
  solve::proofs::BackgroundProver prover(g->task, 60, {}, [] {});
  const std::atomic<bool> interrupted{true};
  prover.wait(interrupted);
  EXPECT_FALSE(prover.proof());
}

// ...and once a plan exists (the planner has one: nothing is left to prove) it stops when told,
// long before its share is over: on the passable twin it would look at projections for the
// whole minute.
TEST(ProjectionProof, TheBackgroundProverStopsOnceAPlanExists) {
  const auto g = ground_problem(railway_domain(), head_on(12, 8, true, 12));
  const auto started = std::chrono::steady_clock::now();
  solve::proofs::BackgroundProver prover(g->task, 60, {}, [] {});
  prover.stop();
  const std::atomic<bool> interrupted{false};
  prover.wait(interrupted);
  EXPECT_FALSE(prover.proof());
  EXPECT_LT(std::chrono::steady_clock::now() - started, std::chrono::seconds(30));  // not the 60 s share
}

// Soundness: the twins (one siding dual gauge), the random routes, the six-point example and
// the published instances all have plans, and no projection may say otherwise. A projection
// that gives up proves nothing either; the state limit keeps the all-atoms scope (every
// turnout's setting) from taking minutes.
solve::proofs::ProverLimits soundness_limits(std::size_t max_objects) {
  solve::proofs::ProverLimits limits;
  limits.max_objects = max_objects;
  limits.max_states = 100'000;
  return limits;
}

TEST(ProjectionProof, NeverOnFeasibleTwinsOrRandomRoutes) {
  for (const auto& [loops, trains] : {std::pair<std::size_t, std::size_t>{2, 2}, {4, 4}, {6, 4}, {12, 8}}) {
    const auto g = ground_problem(railway_domain(), head_on(loops, trains, true, loops));
    EXPECT_FALSE(solve::proofs::prove_by_projections(g->task, soundness_limits(2))) << "twin " << loops << "x" << trains;
  }
  for (std::uint64_t seed = 1; seed <= 24; ++seed) {
    const auto g = ground_problem(railway_domain(), random_route_problem(seed));
    EXPECT_FALSE(solve::proofs::prove_by_projections(g->task, soundness_limits(seed <= 8 ? 3 : 2))) << "route seed " << seed;
  }
  const pddl::Domain domain = railway_domain();
  const pddl::Problem six_point = pddl::parse_problem_file(domain, source_dir() + "/problems/railway/example.pddl");
  EXPECT_FALSE(solve::proofs::prove_by_projections(ground::simplify(ground::ground(domain, six_point)), soundness_limits(3)));
}

TEST(ProjectionProof, NeverOnThePublishedInstances) {
  if (shared_dir().empty()) GTEST_SKIP() << "../shared is absent: the published instances are not checked";
  const std::string railway = shared_dir() + "/benchmarks/railway";
  const pddl::Domain published = pddl::parse_domain_file(railway + "/domain.pddl");
  for (const char* kind : {"nominal", "disrupted"}) {
    for (const auto& entry : std::filesystem::directory_iterator(railway + "/" + kind)) {
      if (entry.path().extension() != ".pddl") continue;
      const pddl::Problem problem = pddl::parse_problem_file(published, entry.path().string());
      const ground::GroundTask task = ground::simplify(ground::ground(published, problem));
      // Pairs on the smaller instances (at most 200 objects), singles on the rest: pairs of 60
      // trains would take minutes.
      const bool small = problem.objects.size() <= 200;
      EXPECT_FALSE(solve::proofs::prove_by_projections(task, soundness_limits(small ? 2 : 1))) << entry.path();
    }
  }
}

// A supplier refills the fuel the consumer uses twice. Setting the supplier aside would leave
// one use of fuel: the projection must refuse (the refill is no token returned, no member of
// a group), not prove the consumer stuck.
TEST(ProjectionProof, RefusesToDropAnObjectWhoseActionsKeepGivingWhatOthersUse) {
  const pddl::Domain domain = pddl::parse_domain_text(R"((define (domain refill) (:requirements :typing :durative-actions)
  (:types consumer supplier)
  (:predicates (fuel) (used-once ?c - consumer) (used-twice ?c - consumer) (refilled ?s - supplier))
  (:durative-action use-first :parameters (?a - consumer) :duration (= ?duration 1)
    :condition (at start (fuel)) :effect (and (at start (not (fuel))) (at end (used-once ?a))))
  (:durative-action use-again :parameters (?a - consumer) :duration (= ?duration 1)
    :condition (and (at start (fuel)) (at start (used-once ?a)))
    :effect (and (at start (not (fuel))) (at end (used-twice ?a))))
  (:durative-action refill :parameters (?a - supplier) :duration (= ?duration 1)
    :condition () :effect (and (at end (fuel)) (at end (refilled ?a))))))");
  const auto g = ground_problem(domain, R"((define (problem p) (:domain refill) (:objects c - consumer s - supplier)
    (:init (fuel)) (:goal (and (used-twice c) (refilled s)))))");
  EXPECT_FALSE(solve::proofs::prove_by_projections(g->task, {}));
  // Without a supplier, no plan exists, and the consumer's projection (the whole task) shows it.
  const auto lone = ground_problem(domain, R"((define (problem p) (:domain refill) (:objects c - consumer)
    (:init (fuel)) (:goal (used-twice c))))");
  const std::optional<solve::proofs::ProjectionProof> proof = solve::proofs::prove_by_projections(lone->task, {});
  ASSERT_TRUE(proof);
  EXPECT_EQ(kept_names(*lone, *proof), (std::vector<std::string>{"c"}));
}

}  // namespace
}  // namespace dartplan::testing
