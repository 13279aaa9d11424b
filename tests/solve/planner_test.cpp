// The planner on temporal fixtures with known optimal makespans, with every encoding; every plan
// is validated as printed (the planner's checker), and the encodings must agree.

#include <gtest/gtest.h>

#include <random>
#include <set>
#include <string>

#include "dartplan/ground/decomposition.hpp"
#include "dartplan/ground/grounder.hpp"
#include "dartplan/ground/simplifier.hpp"
#include "dartplan/solve/decomposed_planner.hpp"
#include "dartplan/solve/lower_bound.hpp"
#include "dartplan/solve/plan_validation.hpp"
#include "dartplan/solve/planner.hpp"
#include "support/pddl_fixtures.hpp"
#include "support/solving.hpp"

namespace dartplan::testing {
namespace {

std::unique_ptr<Solved> solve_with(pddl::Domain domain, const std::string& problem_text, const std::string& encoding,
                                   const std::string& problem_path = "", bool search_first = true) {
  solve::SolveOptions options;
  options.encoding = encoding;
  options.time_limit_seconds = 60;
  options.search_first = search_first;
  return solve_problem(std::move(domain), problem_text, problem_path, options);
}

struct Case {
  const char* name;
  const char* domain;
  const char* problem;
  const char* makespan;  // optimal, as printed
  bool optimal_by_bound;  // the lower bound proves it
};

const char* kChainDomain = R"((define (domain chain) (:requirements :durative-actions)
  (:predicates (a) (b) (c))
  (:durative-action do-a :parameters () :duration (= ?duration 2) :condition () :effect (at end (a)))
  (:durative-action do-b :parameters () :duration (= ?duration 3) :condition (at start (a)) :effect (at end (b)))
  (:durative-action do-c :parameters () :duration (= ?duration 4) :condition (at start (b)) :effect (at end (c)))))";

const char* kAgentsDomain = R"((define (domain agents) (:requirements :typing :durative-actions)
  (:types robot)
  (:predicates (idle ?r - robot) (done ?r - robot))
  (:durative-action work :parameters (?r - robot) :duration (= ?duration 5)
    :condition (at start (idle ?r)) :effect (and (at start (not (idle ?r))) (at end (done ?r))))))";

const char* kMatchDomain = R"((define (domain match) (:requirements :typing :durative-actions)
  (:types match fuse)
  (:predicates (unused ?m - match) (light) (handfree) (mended ?f - fuse))
  (:durative-action light-match :parameters (?m - match) :duration (= ?duration 8)
    :condition (at start (unused ?m))
    :effect (and (at start (not (unused ?m))) (at start (light)) (at end (not (light)))))
  (:durative-action mend :parameters (?f - fuse) :duration (= ?duration 5)
    :condition (and (at start (handfree)) (over all (light)))
    :effect (and (at start (not (handfree))) (at end (handfree)) (at end (mended ?f))))))";

const char* kMachineDomain = R"((define (domain machine) (:requirements :typing :durative-actions)
  (:types job)
  (:predicates (free) (todo ?j - job) (done ?j - job))
  (:durative-action run :parameters (?j - job) :duration (= ?duration 3)
    :condition (and (at start (free)) (at start (todo ?j)))
    :effect (and (at start (not (free))) (at start (not (todo ?j))) (at end (free)) (at end (done ?j))))))";

const char* kInvariantDomain = R"((define (domain invariant) (:requirements :durative-actions)
  (:predicates (door-open) (painted) (closed-once))
  (:durative-action paint :parameters () :duration (= ?duration 4)
    :condition (over all (door-open)) :effect (at end (painted)))
  (:durative-action close :parameters () :duration (= ?duration 1)
    :condition (at start (door-open)) :effect (and (at end (not (door-open))) (at end (closed-once))))))";

// Ringing twice gives `full`: the second ring's end finds `half` from the first. One ground
// action may not overlap itself, in steps or in time, so the second ring starts after the first.
// A switch thrown on, off and on again: turn-on happens twice (the causal encoding needs two
// copies of it). Each job runs while the switch holds still, an ε after it was thrown.
const char* kToggleDomain = R"((define (domain toggle) (:requirements :durative-actions)
  (:predicates (on) (off) (done1) (done2) (done3))
  (:durative-action turn-on :parameters () :duration (= ?duration 1)
    :condition (at start (off)) :effect (and (at start (not (off))) (at end (on))))
  (:durative-action turn-off :parameters () :duration (= ?duration 1)
    :condition (at start (on)) :effect (and (at start (not (on))) (at end (off))))
  (:durative-action job1 :parameters () :duration (= ?duration 1) :condition (over all (on)) :effect (at end (done1)))
  (:durative-action job2 :parameters () :duration (= ?duration 1)
    :condition (and (at start (done1)) (over all (off))) :effect (at end (done2)))
  (:durative-action job3 :parameters () :duration (= ?duration 1)
    :condition (and (at start (done2)) (over all (on))) :effect (at end (done3)))))";

const char* kBellDomain = R"((define (domain bell) (:requirements :durative-actions :conditional-effects)
  (:predicates (half) (full))
  (:durative-action ring :parameters () :duration (= ?duration 10) :condition ()
    :effect (and (at end (half)) (when (at end (half)) (at end (full)))))))";

const std::vector<Case> kCases{
    // Each needs the previous one's end: two ε-separations.
    {"chain", kChainDomain, "(define (problem p) (:domain chain) (:init) (:goal (c)))", "9.002", true},
    {"agents", kAgentsDomain,
     "(define (problem p) (:domain agents) (:objects r1 r2 r3 - robot) (:init (idle r1) (idle r2) (idle r3))"
     " (:goal (and (done r1) (done r2) (done r3))))",
     "5.000", true},
    // Mending only fits inside the match's burning; the match must still finish.
    {"required-concurrency", kMatchDomain,
     "(define (problem p) (:domain match) (:objects m - match f - fuse) (:init (unused m) (handfree))"
     " (:goal (mended f)))",
     "8.000", false},
    // One machine: the second job starts an ε after the first ends.
    {"shared-resource", kMachineDomain,
     "(define (problem p) (:domain machine) (:objects j1 j2 - job) (:init (free) (todo j1) (todo j2))"
     " (:goal (and (done j1) (done j2))))",
     "6.001", false},
    // Closing the door while painting would break paint's invariant: the door may only shut
    // (at close's end) an ε after painting ends.
    {"invariant", kInvariantDomain,
     "(define (problem p) (:domain invariant) (:init (door-open)) (:goal (and (painted) (closed-once))))",
     "4.001", false},
    {"toggle", kToggleDomain, "(define (problem p) (:domain toggle) (:init (off)) (:goal (done3)))", "6.005", false},
    {"no-self-overlap", kBellDomain, "(define (problem p) (:domain bell) (:init) (:goal (full)))", "20.001", false},
};

class PlannerFixtures : public ::testing::TestWithParam<Case> {};

TEST_P(PlannerFixtures, EveryEncodingFindsTheOptimalMakespan) {
  const Case& c = GetParam();
  for (const char* encoding : {"parallel", "sequential", "causal"}) {
    if (std::string(encoding) == "causal" && std::string(c.domain).find("(when") != std::string::npos) {
      // Not expressible there yet, and refused by name rather than solved wrongly.
      EXPECT_THROW(
          {
            try {
              (void)solve_with(pddl::parse_domain_text(c.domain), c.problem, encoding);
            } catch (const encodings::UnsupportedTask& e) {
              EXPECT_NE(std::string(e.what()).find("conditional effects"), std::string::npos) << e.what();
              throw;
            }
          },
          encodings::UnsupportedTask);
      continue;
    }
    // Without the sequential search, which would answer the easy ones before any formula.
    const auto s = solve_with(pddl::parse_domain_text(c.domain), c.problem, encoding, "", /*search_first=*/false);
    ASSERT_EQ(s->result.outcome, solve::Outcome::kPlan) << encoding << ": " << s->result.reason << "\n" << s->text;
    EXPECT_LE(*s->result.lower_bound, s->result.plan.makespan);
    EXPECT_EQ(solve::units_text(s->result.plan.makespan), c.makespan) << encoding << "\n" << s->text;
    EXPECT_EQ(s->result.status, c.optimal_by_bound ? solve::MakespanStatus::kOptimal : solve::MakespanStatus::kOptimalForHorizon)
        << encoding << ": " << s->result.reason;
  }
}

INSTANTIATE_TEST_SUITE_P(Fixtures, PlannerFixtures, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& param) {
                           std::string name = param.param.name;
                           for (char& ch : name) ch = ch == '-' ? '_' : ch;
                           return name;
                         });

TEST(Planner, ProvesUnsolvableFromTheRelaxation) {
  const auto s = solve_with(pddl::parse_domain_text(kMachineDomain),
                            "(define (problem p) (:domain machine) (:objects j1 j2 - job) (:init (free) (todo j1))"
                            " (:goal (and (done j1) (done j2))))",
                            "parallel");
  EXPECT_EQ(s->result.outcome, solve::Outcome::kUnsolvable) << s->result.reason;
}

TEST(Planner, TheCausalEncodingAddsACopyWhenAnActionMustRepeat) {
  const auto s = solve_with(pddl::parse_domain_text(kToggleDomain),
                            "(define (problem p) (:domain toggle) (:init (off)) (:goal (done3)))", "causal", "",
                            /*search_first=*/false);
  ASSERT_EQ(s->result.outcome, solve::Outcome::kPlan) << s->result.reason;
  EXPECT_EQ(s->result.stats.horizon, 2U);  // one copy of turn-on is not enough
  EXPECT_EQ(solve::units_text(s->result.plan.makespan), "6.005") << s->text;
}

class SixPointExample : public ::testing::TestWithParam<const char*> {};

TEST_P(SixPointExample, IsSolvedWithThePapersActions) {
  const std::string root = source_dir();
  const auto s = solve_with(pddl::parse_domain_file(root + "/domains/railway/domain.pddl"), "", GetParam(),
                            root + "/problems/railway/example.pddl");
  ASSERT_EQ(s->result.outcome, solve::Outcome::kPlan) << s->result.reason;
  // Table 1 of the paper as validated in the CLI tests: 134.640 with the ε-separations.
  EXPECT_EQ(solve::units_text(s->result.plan.makespan), "134.640") << s->text;
  EXPECT_EQ(s->result.status, solve::MakespanStatus::kOptimalForHorizon);
  std::multiset<std::string> actions;
  for (const solve::TimedStep& step : s->result.plan.steps) actions.insert(ground::action_name(s->task, s->task.action(step.action)));
  const std::multiset<std::string> table1{
      "(drive-train t1 a b broad)", "(turnout e d c)",           "(drive-train t2 f e meter)",
      "(drive-train t2 e c meter)", "(turnout e c d)",           "(board-passengers t2 s1 c)",
      "(drive-train t1 b d broad)", "(turnout b d c)",           "(board-passengers t1 s1 d)",
      "(drive-train t2 c b meter)", "(drive-train t1 d e broad)", "(drive-train t2 b a meter)",
      "(drive-train t1 e f broad)"};
  EXPECT_EQ(actions, table1) << s->text;
}

INSTANTIATE_TEST_SUITE_P(Encodings, SixPointExample, ::testing::Values("parallel", "causal"));

// A hand-built route (tools/route-instance.sh 2 2): two trains in opposite directions through
// two passing loops, stopping at both. Long chains of moves are what the causal encoding is for.
TEST(Planner, TheCausalEncodingSolvesARouteThroughPassingLoops) {
  const std::string root = source_dir();
  const auto s = solve_with(pddl::parse_domain_file(root + "/domains/railway/domain.pddl"), "", "causal",
                            root + "/tests/fixtures/solve/route-2-2.pddl");
  ASSERT_EQ(s->result.outcome, solve::Outcome::kPlan) << s->result.reason;  // validated as printed
  EXPECT_GE(s->result.plan.makespan, *s->result.lower_bound);
  EXPECT_GE(s->result.plan.steps.size(), 18U) << s->text;  // 14 drives and 4 boardings at least
}

TEST(Planner, SolvesPublishedInstanceP1Optimally) {
  const std::string shared = shared_dir();
  if (shared.empty()) GTEST_SKIP() << "../shared is absent";
  const auto s = solve_with(pddl::parse_domain_file(source_dir() + "/domains/railway/domain.pddl"), "", "parallel",
                            shared + "/benchmarks/railway/nominal/p1.pddl");
  ASSERT_EQ(s->result.outcome, solve::Outcome::kPlan) << s->result.reason;
  EXPECT_EQ(solve::units_text(s->result.plan.makespan), "24.010");  // POPF 24.01; OPTIC 24.009 is 0.001 short
  EXPECT_EQ(s->result.status, solve::MakespanStatus::kOptimal);
}

// Random job-shop-like instances: jobs of random durations on a few machines, some jobs needing
// another job done first. Every encoding must find valid plans of the same optimal makespan.
TEST(Planner, RandomSchedulingInstancesAgreeAcrossEncodings) {
  const char* domain = R"((define (domain shop) (:requirements :typing :durative-actions :numeric-fluents)
  (:types job machine)
  (:predicates (free ?m - machine) (todo ?j - job) (done ?j - job) (after ?j ?k - job) (ready ?j - job))
  (:functions (length ?j - job))
  (:durative-action run :parameters (?j - job ?m - machine) :duration (= ?duration (length ?j))
    :condition (and (at start (free ?m)) (at start (todo ?j)) (at start (ready ?j)))
    :effect (and (at start (not (free ?m))) (at start (not (todo ?j))) (at end (free ?m)) (at end (done ?j))))
  (:durative-action release :parameters (?j ?k - job) :duration (= ?duration 1)
    :condition (and (at start (after ?k ?j)) (at start (done ?j)))
    :effect (at end (ready ?k)))))";
  std::mt19937 rng(7);
  for (int round = 0; round < 6; ++round) {
    const int jobs = 2 + static_cast<int>(rng() % 3);
    const int machines = 1 + static_cast<int>(rng() % 2);
    std::string objects, init, goal;
    for (int j = 0; j < jobs; ++j) {
      objects += " j" + std::to_string(j);
      init += " (todo j" + std::to_string(j) + ") (= (length j" + std::to_string(j) + ") " +
              std::to_string(1 + rng() % 5) + "." + std::to_string(rng() % 10) + ")";
      if (j > 0 && rng() % 2 == 0) {
        init += " (after j" + std::to_string(j) + " j" + std::to_string(j - 1) + ")";
      } else {
        init += " (ready j" + std::to_string(j) + ")";
      }
      goal += " (done j" + std::to_string(j) + ")";
    }
    objects += " - job";
    for (int m = 0; m < machines; ++m) {
      objects += " m" + std::to_string(m);
      init += " (free m" + std::to_string(m) + ")";
    }
    const std::string problem = "(define (problem r) (:domain shop) (:objects" + objects + " - machine) (:init" + init +
                                ") (:goal (and" + goal + ")))";
    const auto parallel = solve_with(pddl::parse_domain_text(domain), problem, "parallel", "", /*search_first=*/false);
    ASSERT_EQ(parallel->result.outcome, solve::Outcome::kPlan) << problem << "\n" << parallel->result.reason;
    for (const char* other : {"sequential", "causal"}) {
      const auto s = solve_with(pddl::parse_domain_text(domain), problem, other, "", /*search_first=*/false);
      ASSERT_EQ(s->result.outcome, solve::Outcome::kPlan) << other << "\n" << problem << "\n" << s->result.reason;
      EXPECT_EQ(parallel->result.plan.makespan, s->result.plan.makespan)
          << problem << "\nparallel:\n" << parallel->text << other << ":\n" << s->text;
    }
  }
}

TEST(Decomposition, SplitsActionsThatShareNoAtomIntoParts) {
  const pddl::Domain domain = pddl::parse_domain_text(kAgentsDomain);
  const pddl::Problem problem = pddl::parse_problem_text(
      domain, "(define (problem p) (:domain agents) (:objects r1 r2 r3 - robot) (:init (idle r1) (idle r2) (idle r3))"
              " (:goal (and (done r1) (done r2) (done r3))))");
  const ground::GroundTask task = ground::simplify(ground::ground(domain, problem));
  const std::vector<ground::TaskPart> parts = ground::split_independent(task);
  ASSERT_EQ(parts.size(), 3U);
  std::set<std::string> names;
  for (const ground::TaskPart& part : parts) {
    ASSERT_EQ(part.task.actions.size(), 1U);
    ASSERT_EQ(part.task.goal.size(), 1U);
    ASSERT_EQ(part.task.goal[0].literals.size(), 1U);
    // The part's action is the whole task's action it maps to, and its goal is that robot's.
    const std::string name = ground::action_name(part.task, part.task.actions[0]);
    EXPECT_EQ(name, ground::action_name(task, task.action(part.actions[0])));
    EXPECT_EQ(ground::atom_name(part.task, part.task.atom(part.task.goal[0].literals[0].atom)),
              "(done " + name.substr(6, 2) + ")");
    names.insert(name);
  }
  EXPECT_EQ(names.size(), 3U);
}

TEST(Decomposition, ThePlannerOverPartsFindsWhatTheWholePlannerFinds) {
  const std::string shared = shared_dir();
  if (shared.empty()) GTEST_SKIP() << "../shared is absent";
  for (const char* instance : {"nominal/p3.pddl", "disrupted/p104.pddl"}) {
    const pddl::Domain domain = pddl::parse_domain_file(source_dir() + "/domains/railway/domain.pddl");
    const pddl::Problem problem = pddl::parse_problem_file(domain, shared + "/benchmarks/railway/" + instance);
    const ground::GroundTask task = ground::simplify(ground::ground(domain, problem));
    ASSERT_GT(ground::split_independent(task).size(), 1U) << instance;
    solve::SolveObserver quiet;
    solve::SolveOptions options;
    solve::Planner whole(task, options, quiet, solve::validating_checker(domain, problem, task, options.epsilon));
    solve::DecomposedPlanner parts(task, options, quiet, solve::validating_checker(domain, problem, task, options.epsilon));
    const solve::SolveResult a = whole.solve();
    const solve::SolveResult b = parts.solve();
    ASSERT_EQ(a.outcome, solve::Outcome::kPlan) << a.reason;
    ASSERT_EQ(b.outcome, solve::Outcome::kPlan) << b.reason;
    EXPECT_EQ(a.plan.makespan, b.plan.makespan) << instance;
    EXPECT_EQ(a.status, b.status) << instance;
  }
}

}  // namespace
}  // namespace dartplan::testing
