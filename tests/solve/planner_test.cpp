// The planner as a whole: proofs of no plan, the causal encoding's copies, the paper's six-point
// example, routes, a published instance, and solving part by part. Every plan is validated as
// printed (the planner's checker). What every encoding must do is in tests/encodings/.

#include <gtest/gtest.h>

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "dartplan/encodings/encoding.hpp"
#include "dartplan/ground/decomposition.hpp"
#include "dartplan/ground/grounder.hpp"
#include "dartplan/ground/simplifier.hpp"
#include "dartplan/solve/decomposed_planner.hpp"
#include "dartplan/solve/lower_bound.hpp"
#include "dartplan/solve/plan_validation.hpp"
#include "dartplan/solve/planner.hpp"
#include "dartplan/solve/sequential_search.hpp"
#include "dartplan/railway/generator.hpp"
#include "dartplan/railway/pddl_writer.hpp"
#include "support/pddl_fixtures.hpp"
#include "support/solving.hpp"
#include "support/temporal_fixtures.hpp"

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

TEST(Planner, ProvesUnsolvableFromTheRelaxation) {
  const auto s = solve_with(pddl::parse_domain_text(temporal_fixture("shared_resource").domain),
                            "(define (problem p) (:domain machine) (:objects j1 j2 - job) (:init (free) (todo j1))"
                            " (:goal (and (done j1) (done j2))))",
                            "parallel");
  EXPECT_EQ(s->result.outcome, solve::Outcome::kUnsolvable) << s->result.reason;
}

TEST(Planner, TheCausalEncodingAddsACopyWhenAnActionMustRepeat) {
  const auto s = solve_with(pddl::parse_domain_text(temporal_fixture("toggle").domain),
                            "(define (problem p) (:domain toggle) (:init (off)) (:goal (done3)))", "causal", "",
                            /*search_first=*/false);
  ASSERT_EQ(s->result.outcome, solve::Outcome::kPlan) << s->result.reason;
  EXPECT_EQ(s->result.stats.horizon, 2U);  // one copy of turn-on is not enough
  EXPECT_EQ(units_text(s->result.plan.makespan), "6.005") << s->text;
}

class SixPointExample : public ::testing::TestWithParam<const char*> {};

TEST_P(SixPointExample, IsSolvedWithThePapersActions) {
  const std::string root = source_dir();
  const auto s = solve_with(pddl::parse_domain_file(root + "/domains/railway/domain.pddl"), "", GetParam(),
                            root + "/problems/railway/example.pddl");
  ASSERT_EQ(s->result.outcome, solve::Outcome::kPlan) << s->result.reason;
  // Table 1 of the paper as validated in the CLI tests: 134.640 with the ε-separations.
  EXPECT_EQ(units_text(s->result.plan.makespan), "134.640") << s->text;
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

// A first horizon that could not be encoded in the time left is not started: the answer says
// what was predicted, rather than coming after memory filled up to the limit.
TEST(Planner, DoesNotStartAFirstHorizonThatCannotBeEncodedInTheTimeLeft) {
  railway::RouteParams params;
  params.loops = 8;
  params.trains = 8;
  params.seed = 1;
  solve::SolveOptions options;
  options.encoding = "parallel";
  options.planner_picks_encoding = false;
  options.search_first = false;
  options.time_limit_seconds = 2;  // the parallel encoding's first horizon: some 3 M assertions
  const auto s = solve_problem(pddl::parse_domain_file(source_dir() + "/domains/railway/domain.pddl"),
                               railway::write_problem(railway::generate_route(params)), "", options);
  ASSERT_EQ(s->result.outcome, solve::Outcome::kNoPlan) << s->result.reason;
  EXPECT_NE(s->result.reason.find("of the parallel encoding (predicted: "), std::string::npos) << s->result.reason;
  EXPECT_NE(s->result.reason.find("does not fit in the"), std::string::npos) << s->result.reason;
  EXPECT_EQ(s->result.stats.size.assertions, 0U);  // nothing was encoded
}

// Watches large-neighbourhood search: counts its calls, and stops the planner once a plan is at
// most `target` (so that the test does not wait for the time limit).
class StopAtTarget : public solve::SolveObserver {
 public:
  explicit StopAtTarget(std::int64_t target) : target_(target) {}
  void watch(solve::Planner& planner) { planner_ = &planner; }
  void on_plan(const solve::TimedPlan& plan, std::size_t, const std::string&) override {
    if (plan.makespan <= target_ && planner_) planner_->interrupt();
  }
  void on_neighbourhood(const std::string&, std::int64_t, const std::string&, double) override { ++calls; }
  std::size_t calls = 0;

 private:
  std::int64_t target_;
  solve::Planner* planner_ = nullptr;
};

// Two trains head-on through three loops: the interleaving search's plan (303.437) has the
// second train wait longer than it must; large-neighbourhood search, with one train held fixed
// at a time, brings it to 214.977 (lower bound 200.925) in about 3 s. Stops at 80 %.
TEST(Planner, LargeNeighbourhoodSearchImprovesOnTheSearchPlan) {
  railway::RouteParams params;
  params.loops = 3;
  params.trains = 2;
  auto s = std::make_unique<Solved>();
  s->domain = pddl::parse_domain_file(source_dir() + "/domains/railway/domain.pddl");
  s->problem = pddl::parse_problem_text(s->domain, railway::write_problem(railway::generate_route(params)));
  s->task = ground::simplify(ground::ground(s->domain, s->problem));
  const std::optional<solve::TimedPlan> woven = solve::find_interleaved_plan(s->task, 1, {600, 2'000'000, nullptr});
  ASSERT_TRUE(woven);
  solve::SolveOptions options;
  options.time_limit_seconds = 40;
  options.lns_share = 1;
  StopAtTarget observer(woven->makespan * 4 / 5);
  solve::Planner planner(s->task, options, observer, solve::validating_checker(s->domain, s->problem, s->task, options.epsilon));
  observer.watch(planner);
  const solve::SolveResult result = planner.solve();
  ASSERT_EQ(result.outcome, solve::Outcome::kPlan) << result.reason;  // validated as printed
  EXPECT_LE(result.plan.makespan * 5, woven->makespan * 4) << result.plan.makespan << " vs " << woven->makespan;
  EXPECT_GT(observer.calls, 0U);
}

// Fuses mended by the light of matches, one hand for mending: the goal falls into groups (a
// fuse each), so large-neighbourhood search would run, but the whole task in the causal
// encoding, with the matches and fuses used in order and the hand's holders ordered, decides
// first: the plan is optimal for one copy of each action.
class CountsProbes : public solve::SolveObserver {
 public:
  void on_probe(const std::string& encoding, double, std::optional<std::int64_t>) override { probed.push_back(encoding); }
  void on_neighbourhood(const std::string&, std::int64_t, const std::string&, double) override { ++neighbourhoods; }
  std::vector<std::string> probed;
  std::size_t neighbourhoods = 0;
};

TEST(Planner, TheWholeTaskDecidesBeforeNeighbourhoodsWhereItCan) {
  const pddl::Domain domain = pddl::parse_domain_text(R"((define (domain cellar) (:requirements :typing :durative-actions)
  (:types match fuse)
  (:predicates (unlit ?m - match) (light ?m - match) (hand-free) (mended ?f - fuse))
  (:durative-action strike :parameters (?m - match) :duration (= ?duration 8)
    :condition (at start (unlit ?m))
    :effect (and (at start (not (unlit ?m))) (at start (light ?m)) (at end (not (light ?m)))))
  (:durative-action mend :parameters (?f - fuse ?m - match) :duration (= ?duration 3)
    :condition (and (at start (hand-free)) (over all (light ?m)))
    :effect (and (at start (not (hand-free))) (at end (hand-free)) (at end (mended ?f))))))");
  const pddl::Problem problem = pddl::parse_problem_text(domain, R"((define (problem p) (:domain cellar)
  (:objects m1 m2 - match f1 f2 f3 f4 - fuse)
  (:init (unlit m1) (unlit m2) (hand-free))
  (:goal (and (mended f1) (mended f2) (mended f3) (mended f4)))))");
  const ground::GroundTask task = ground::simplify(ground::ground(domain, problem));
  for (const double share : {0.1, 0.0}) {
    solve::SolveOptions options;
    options.time_limit_seconds = share > 0 ? 60 : 3;
    options.proof_probe_share = share;
    options.planner_picks_encoding = true;  // as `dartplan solve` without --encoding
    CountsProbes observer;
    solve::Planner planner(task, options, observer, solve::validating_checker(domain, problem, task, options.epsilon));
    const solve::SolveResult result = planner.solve();
    ASSERT_EQ(result.outcome, solve::Outcome::kPlan) << result.reason;  // validated as printed
    if (share == 0) {
      EXPECT_TRUE(observer.probed.empty());
      EXPECT_GT(observer.neighbourhoods, 0U);
      continue;
    }
    EXPECT_EQ(observer.probed, std::vector<std::string>{"causal"});
    EXPECT_EQ(observer.neighbourhoods, 0U);
    EXPECT_EQ(result.status, solve::MakespanStatus::kOptimalForHorizon) << result.reason;
    EXPECT_NE(result.reason.find("the whole task in the causal encoding"), std::string::npos) << result.reason;
    // Two fuses to a match, one after the other, an ε apart: 2 x (3 + 3) + ε-separations.
    EXPECT_LT(result.plan.makespan, 16000) << result.plan.makespan;
  }
}

// Two trains head-on through three loops (route seed 3): a short first probe of the whole task
// ends with its bisection undecided, large-neighbourhood search finds better, and the probe runs
// again from the better plan, starting above what the first proved: it decides (optimal for
// one copy of each action) long before the limit.
class WatchesProbes : public solve::SolveObserver {
 public:
  void on_probe(const std::string&, double, std::optional<std::int64_t> floor) override { floors.push_back(floor); }
  void on_check(std::size_t, std::optional<std::int64_t> bound, const std::string&, const encodings::EncodingSize&,
                double) override {
    if (floors.size() == 2 && bound && (!lowest_again || *bound < *lowest_again)) lowest_again = bound;
  }
  std::vector<std::optional<std::int64_t>> floors;
  std::optional<std::int64_t> lowest_again;  // the smallest makespan the second probe asked for
};

TEST(Planner, TheWholeTaskIsProbedAgainFromTheNeighbourhoodsBetterPlan) {
  railway::RouteParams params;
  params.loops = 3;
  params.trains = 2;
  params.seed = 3;
  const pddl::Domain domain = pddl::parse_domain_file(source_dir() + "/domains/railway/domain.pddl");
  const pddl::Problem problem = pddl::parse_problem_text(domain, railway::write_problem(railway::generate_route(params)));
  const ground::GroundTask task = ground::simplify(ground::ground(domain, problem));
  solve::SolveOptions options;
  options.time_limit_seconds = 60;
  options.planner_picks_encoding = true;  // as `dartplan solve` without --encoding
  // 0.75 s: the warm start and the check at the lower bound (done by 0.3-0.4 s here), then too
  // little to bisect to the end (which takes until 1.25 s since used copies leave their trains'
  // way on within the makespan; with 1.2 s the first probe sometimes decided alone).
  options.proof_probe_share = 0.0125;
  WatchesProbes observer;
  solve::Planner planner(task, options, observer, solve::validating_checker(domain, problem, task, options.epsilon));
  const solve::SolveResult result = planner.solve();
  ASSERT_EQ(result.outcome, solve::Outcome::kPlan) << result.reason;  // validated as printed
  EXPECT_EQ(result.status, solve::MakespanStatus::kOptimalForHorizon) << result.reason;
  EXPECT_NE(result.reason.find("the whole task in the causal encoding"), std::string::npos) << result.reason;
  ASSERT_EQ(observer.floors.size(), 2U);
  EXPECT_FALSE(observer.floors[0]);
  ASSERT_TRUE(observer.floors[1]);
  EXPECT_GT(*observer.floors[1], *result.lower_bound);  // at least the lower bound's check was proven
  ASSERT_TRUE(observer.lowest_again);
  EXPECT_GE(*observer.lowest_again, *observer.floors[1]);  // nothing below it asked again
  EXPECT_LT(result.plan.makespan, 250'000) << result.plan.makespan;  // the probe's 338.771 start, LNS's 232.5
}

// No encoding expresses numeric fluents: the search's plan is the answer, and the reason says
// what the encoding lacks; without the search, the task is refused by name.
TEST(Planner, AnswersWithTheSearchsPlanWhereTheEncodingCannotExpressTheTask) {
  const std::string dir = source_dir() + "/tests/fixtures/solve/";
  const auto s = solve_with(pddl::parse_domain_file(dir + "recharge-domain.pddl"), "", "parallel", dir + "recharge-problem.pddl");
  ASSERT_EQ(s->result.outcome, solve::Outcome::kPlan) << s->result.reason;  // validated as printed
  EXPECT_EQ(s->result.stop, solve::StopReason::kNoEncoding);
  EXPECT_EQ(s->result.status, solve::MakespanStatus::kBestFound);
  EXPECT_NE(s->result.reason.find("numeric fluents"), std::string::npos) << s->result.reason;
  EXPECT_NE(s->text.find("(recharge r b)"), std::string::npos) << s->text;
  EXPECT_THROW((void)solve_with(pddl::parse_domain_file(dir + "recharge-domain.pddl"), "", "parallel",
                                dir + "recharge-problem.pddl", false),
               encodings::UnsupportedTask);
}

TEST(Planner, SolvesPublishedInstanceP1Optimally) {
  const std::string shared = shared_dir();
  if (shared.empty()) GTEST_SKIP() << "../shared is absent";
  const auto s = solve_with(pddl::parse_domain_file(source_dir() + "/domains/railway/domain.pddl"), "", "parallel",
                            shared + "/benchmarks/railway/nominal/p1.pddl");
  ASSERT_EQ(s->result.outcome, solve::Outcome::kPlan) << s->result.reason;
  EXPECT_EQ(units_text(s->result.plan.makespan), "24.010");  // POPF 24.01; OPTIC 24.009 is 0.001 short
  EXPECT_EQ(s->result.status, solve::MakespanStatus::kOptimal);
}

TEST(Decomposition, SplitsActionsThatShareNoAtomIntoParts) {
  const pddl::Domain domain = pddl::parse_domain_text(temporal_fixture("agents").domain);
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
    const std::string name = ground::action_name(part.task, part.task.action(ground::ActionId{0U}));
    EXPECT_EQ(name, ground::action_name(task, task.action(part.actions[ground::ActionId{0U}])));
    EXPECT_EQ(ground::atom_name(part.task, part.task.atom(part.task.goal[0].literals[0].atom)),
              "(done " + name.substr(6, 2) + ")");
    names.insert(name);
  }
  EXPECT_EQ(names.size(), 3U);
}

TEST(Decomposition, ATaskOfOneGroupHasNoParts) {
  const pddl::Domain domain = pddl::parse_domain_text(temporal_fixture("agents").domain);
  const pddl::Problem problem = pddl::parse_problem_text(
      domain, "(define (problem p) (:domain agents) (:objects r1 - robot) (:init (idle r1)) (:goal (done r1)))");
  EXPECT_TRUE(ground::split_independent(ground::simplify(ground::ground(domain, problem))).empty());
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
