// The admissible makespan bounds: temporal h-max over atoms and temporal h² over pairs.

#include <gtest/gtest.h>

#include <deque>
#include <string>

#include "dartplan/ground/grounder.hpp"
#include "dartplan/ground/simplifier.hpp"
#include "dartplan/railway/generator.hpp"
#include "dartplan/railway/pddl_writer.hpp"
#include "dartplan/solve/lower_bound.hpp"
#include "dartplan/solve/plan_validation.hpp"
#include "dartplan/solve/planner.hpp"
#include "dartplan/solve/sequential_search.hpp"
#include "support/pddl_fixtures.hpp"
#include "support/random_routes.hpp"

namespace dartplan::testing {
namespace {

// `finish` adds q but takes p away with it; only `restore`, 5 long, brings p back.
const char* kTradeDomain = R"((define (domain trade) (:requirements :durative-actions)
  (:predicates (p) (q))
  (:durative-action finish :parameters () :duration (= ?duration 2)
    :condition (at start (p)) :effect (and (at end (q)) (at end (not (p)))))
  (:durative-action restore :parameters () :duration (= ?duration 5) :condition () :effect (at end (p)))))";

struct Grounded {
  pddl::Domain domain;
  pddl::Problem problem;
  ground::GroundTask task;
};

Grounded ground_text(const char* domain, const std::string& problem) {
  Grounded g;
  g.domain = pddl::parse_domain_text(domain);
  g.problem = pddl::parse_problem_text(g.domain, problem);
  g.task = ground::simplify(ground::ground(g.domain, g.problem));
  return g;
}

solve::SolveResult solve_task(const Grounded& g) {
  solve::SolveOptions options;
  options.time_limit_seconds = 30;
  solve::SolveObserver quiet;
  solve::Planner planner(g.task, options, quiet, solve::validating_checker(g.domain, g.problem, g.task, options.epsilon));
  return planner.solve();
}

TEST(LowerBound, PairsSeeThatTheHappeningAddingOneGoalAtomDeletesTheOther) {
  const Grounded g = ground_text(kTradeDomain, "(define (problem t) (:domain trade) (:init (p)) (:goal (and (p) (q))))");
  // Atom by atom: q at 2, p from the start.
  EXPECT_EQ(solve::makespan_lower_bound(g.task, 1), std::optional<std::int64_t>(2000));
  // Together: p must come back after finish's end, and restore's end is 5 at the earliest.
  const auto pairs = solve::pair_lower_bound(g.task, 1);
  ASSERT_TRUE(pairs.has_value());
  EXPECT_EQ(pairs->makespan, std::optional<std::int64_t>(5000));
  const solve::SolveResult r = solve_task(g);
  ASSERT_EQ(r.outcome, solve::Outcome::kPlan) << r.reason;
  EXPECT_EQ(units_text(r.plan.makespan), "5.000");
  EXPECT_EQ(r.status, solve::MakespanStatus::kOptimal) << r.reason;
}

TEST(LowerBound, PairsProveGoalAtomsThatNeverHoldTogetherUnsolvable) {
  const Grounded g = ground_text(
      R"((define (domain trade) (:requirements :durative-actions) (:predicates (p) (q))
  (:durative-action finish :parameters () :duration (= ?duration 2)
    :condition (at start (p)) :effect (and (at end (q)) (at end (not (p)))))))",
      "(define (problem t) (:domain trade) (:init (p)) (:goal (and (p) (q))))");
  ASSERT_EQ(solve::makespan_lower_bound(g.task, 1), std::optional<std::int64_t>(2000));  // each alone: fine
  const auto pairs = solve::pair_lower_bound(g.task, 1);
  ASSERT_TRUE(pairs.has_value());
  EXPECT_FALSE(pairs->makespan.has_value());
  ASSERT_TRUE(pairs->never_together.has_value());
  const solve::SolveResult r = solve_task(g);
  EXPECT_EQ(r.outcome, solve::Outcome::kUnsolvable);
  EXPECT_NE(r.reason.find("(p) and (q) can never hold together"), std::string::npos) << r.reason;
}

// Within one happening's conditions, pairs are read an ε after the state that made them; a
// start and its end are the duration apart, however the conditions line up.
TEST(LowerBound, PairsAreNeverLooserThanSingleAtoms) {
  const char* chain = R"((define (domain chain) (:requirements :durative-actions)
  (:predicates (a) (b) (c))
  (:durative-action do-a :parameters () :duration (= ?duration 2) :condition () :effect (at end (a)))
  (:durative-action do-b :parameters () :duration (= ?duration 3) :condition (at start (a)) :effect (at end (b)))
  (:durative-action do-c :parameters () :duration (= ?duration 4) :condition (and (at start (b)) (at start (a)))
    :effect (at end (c)))))";
  const Grounded g = ground_text(chain, "(define (problem p) (:domain chain) (:init) (:goal (and (a) (c))))");
  const auto pairs = solve::pair_lower_bound(g.task, 1);
  ASSERT_TRUE(pairs.has_value());
  EXPECT_EQ(solve::makespan_lower_bound(g.task, 1), std::optional<std::int64_t>(9002));
  EXPECT_EQ(pairs->makespan, std::optional<std::int64_t>(9002));
}

TEST(LowerBound, PairsGiveUpBeyondTheirBudget) {
  const Grounded g = ground_text(kTradeDomain, "(define (problem t) (:domain trade) (:init (p)) (:goal (and (p) (q))))");
  EXPECT_FALSE(solve::pair_lower_bound(g.task, 1, /*budget=*/3).has_value());
}

// A negative condition waits for a happening that deletes its atom.
TEST(LowerBound, NegativeConditionsWaitForTheirAtomsDeletion) {
  const Grounded g = ground_text(R"((define (domain gate) (:requirements :durative-actions :negative-preconditions)
  (:predicates (busy) (done))
  (:durative-action unlock :parameters () :duration (= ?duration 4) :condition (at start (busy))
    :effect (at end (not (busy))))
  (:durative-action go :parameters () :duration (= ?duration 3) :condition (at start (not (busy)))
    :effect (at end (done)))))",
                                 "(define (problem g) (:domain gate) (:init (busy)) (:goal (done)))");
  EXPECT_EQ(solve::makespan_lower_bound(g.task, 1), std::optional<std::int64_t>(3000));  // (not (busy)) unseen
  const std::optional<ground::GroundTask> complemented = solve::complement_negations(g.task);
  ASSERT_TRUE(complemented.has_value());
  EXPECT_EQ(complemented->atoms.size(), g.task.atoms.size() + 1);
  EXPECT_EQ(solve::makespan_lower_bound(*complemented, 1), std::optional<std::int64_t>(7001));  // 4 + ε + 3
  const solve::SolveResult r = solve_task(g);
  ASSERT_EQ(r.outcome, solve::Outcome::kPlan) << r.reason;
  EXPECT_EQ(units_text(r.plan.makespan), "7.001");
  EXPECT_EQ(r.status, solve::MakespanStatus::kOptimal) << r.reason;
  EXPECT_FALSE(solve::complement_negations(ground_text(kTradeDomain, "(define (problem t) (:domain trade) (:init (p))"
                                                                     " (:goal (q)))").task).has_value());
}

// The published disrupted instances where a rescued train could, atom by atom, also drive
// itself (drive-assisted-train gives it engine-not-damaged at its start point as it leaves):
// with pairs the bound is the rescue's own length, and the plans are proven optimal.
TEST(LowerBound, ProvesThePublishedRescuesOptimal) {
  const std::string shared = shared_dir();
  if (shared.empty()) GTEST_SKIP() << "../shared is absent";
  const pddl::Domain domain = pddl::parse_domain_file(source_dir() + "/domains/railway/domain.pddl");
  for (const char* instance : {"p101", "p116", "p150"}) {
    const pddl::Problem problem = pddl::parse_problem_file(domain, shared + "/benchmarks/railway/disrupted/" + instance + ".pddl");
    Grounded g{domain, problem, ground::simplify(ground::ground(domain, problem))};
    const solve::SolveResult r = solve_task(g);
    ASSERT_EQ(r.outcome, solve::Outcome::kPlan) << instance << ": " << r.reason;
    EXPECT_EQ(r.status, solve::MakespanStatus::kOptimal) << instance << ": " << r.reason;
  }
}

// Atoms that only a timed initial literal makes true are reachable from its time: the bound
// must not call such a task unsolvable (IPC satellite with time windows once was).
TEST(LowerBound, CountsTimedInitialLiteralsFromTheirTime) {
  const std::string dir = source_dir() + "/tests/fixtures/grounding/";
  const pddl::Domain domain = pddl::parse_domain_file(dir + "tils-domain.pddl");
  const pddl::Problem problem = pddl::parse_problem_file(domain, dir + "tils-problem.pddl");
  const ground::GroundTask task = ground::ground(domain, problem);
  // (ship a) needs the window, open from 10, over all: its end an ε after 10 at the earliest.
  EXPECT_EQ(solve::makespan_lower_bound(task, 1), std::optional<std::int64_t>(10001));
  // And the plan waits for the window: the bound stays below it.
  solve::SolveObserver quiet;
  solve::Planner planner(task, {}, quiet, solve::validating_checker(domain, problem, task, Rational(1, 1000)));
  const solve::SolveResult result = planner.solve();
  ASSERT_EQ(result.outcome, solve::Outcome::kPlan) << result.reason;
  EXPECT_EQ(result.plan.makespan, 13001);
}

// A goal atom a timed literal gives costs the makespan nothing: the goal is read after the last
// literal, the makespan ends with the last action. Ship ends at 3; (late) comes at 20.
TEST(LowerBound, AGoalAtomATimedLiteralGivesCostsNothing) {
  const pddl::Domain domain = pddl::parse_domain_text(R"((define (domain late) (:requirements :durative-actions :timed-initial-literals)
  (:predicates (shipped) (late))
  (:durative-action ship :parameters () :duration (= ?duration 3) :condition () :effect (at end (shipped)))))");
  const pddl::Problem problem =
      pddl::parse_problem_text(domain, "(define (problem p) (:domain late) (:init (at 20 (late))) (:goal (and (shipped) (late))))");
  const ground::GroundTask task = ground::simplify(ground::ground(domain, problem));
  EXPECT_EQ(solve::makespan_lower_bound(task, 1), std::optional<std::int64_t>(3000));
}

// Three trucks must cross one bridge, one at a time: the one-machine bound is the optimum
// (three crossings of 10 and two ε gaps), which h-max (one crossing) cannot see, and the plan
// meets it, so it is proven optimal.
TEST(OneMachine, TrucksCrossingOneBridgeWaitForEachOther) {
  const char* domain = R"((define (domain bridge) (:requirements :typing :durative-actions)
  (:types truck side)
  (:predicates (at ?t - truck ?s - side) (bridge-free) (road ?a ?b - side))
  (:durative-action cross :parameters (?t - truck ?a ?b - side) :duration (= ?duration 10)
    :condition (and (at start (at ?t ?a)) (at start (road ?a ?b)) (at start (bridge-free)))
    :effect (and (at start (not (at ?t ?a))) (at start (not (bridge-free)))
                 (at end (at ?t ?b)) (at end (bridge-free))))))";
  const Grounded g = ground_text(domain, R"((define (problem p) (:domain bridge)
    (:objects t1 t2 t3 - truck west east - side)
    (:init (at t1 west) (at t2 west) (at t3 east) (bridge-free) (road west east) (road east west))
    (:goal (and (at t1 east) (at t2 east) (at t3 west)))))");
  const solve::EarliestTimes earliest = solve::earliest_times(g.task, 1);
  EXPECT_EQ(solve::makespan_lower_bound(g.task, earliest), std::optional<std::int64_t>(10000));
  const std::optional<solve::ResourceBound> bound = solve::resource_lower_bound(g.task, earliest.happenings, 1);
  ASSERT_TRUE(bound);
  EXPECT_EQ(bound->makespan, 30002);
  EXPECT_EQ(bound->jobs, 3U);
  const solve::SolveResult r = solve_task(g);
  ASSERT_EQ(r.outcome, solve::Outcome::kPlan) << r.reason;
  EXPECT_EQ(r.plan.makespan, 30002);
  EXPECT_EQ(r.status, solve::MakespanStatus::kOptimal) << r.reason;
}

// The random routes (support/random_routes.hpp) that the interleaving search plans, with that
// plan, validated: set up once per test process for the bounds checked against it below.
struct RandomRoute {
  std::uint64_t seed = 0;
  pddl::Problem problem;
  ground::GroundTask task;
  std::optional<ground::GroundTask> complemented;
  solve::TimedPlan plan;
  const ground::GroundTask& relaxed() const { return complemented ? *complemented : task; }
};

const std::deque<RandomRoute>& planned_random_routes() {
  static const pddl::Domain domain = pddl::parse_domain_file(source_dir() + "/domains/railway/domain.pddl");
  static const std::deque<RandomRoute> routes = [] {
    std::deque<RandomRoute> out;
    for (std::uint64_t seed = 1; seed <= 24; ++seed) {
      RandomRoute& r = out.emplace_back();  // in place: the task points at its problem
      r.seed = seed;
      r.problem = pddl::parse_problem_text(domain, random_route_problem(seed));
      r.task = ground::simplify(ground::ground(domain, r.problem));
      std::optional<solve::TimedPlan> plan = solve::find_interleaved_plan(r.task, 1, {600, 2'000'000, nullptr});
      if (!plan) {
        out.pop_back();
        continue;
      }
      EXPECT_EQ(solve::validating_checker(domain, r.problem, r.task, Rational(1, 1000))(*plan), "") << "seed " << seed;
      r.plan = std::move(*plan);
      r.complemented = solve::complement_negations(r.task);
    }
    return out;
  }();
  return routes;
}

// On the random routes (support/random_routes.hpp) the one-machine bound is never above a
// valid plan (the interleaving search's, validated here), and on most routes it
// is above h-max (the single-track segments every train must cross).
TEST(OneMachine, NeverExceedsAValidPlanOnRandomRoutes) {
  std::size_t above_hmax = 0;
  for (const RandomRoute& r : planned_random_routes()) {
    const solve::EarliestTimes earliest = solve::earliest_times(r.relaxed(), 1);
    const std::optional<solve::ResourceBound> bound = solve::resource_lower_bound(r.relaxed(), earliest.happenings, 1);
    if (!bound) continue;
    EXPECT_LE(bound->makespan, r.plan.makespan) << "seed " << r.seed;
    if (bound->makespan > solve::makespan_lower_bound(r.relaxed(), earliest).value_or(0)) ++above_hmax;
  }
  const std::size_t checked = planned_random_routes().size();
  EXPECT_GE(checked, 20U);
  EXPECT_GE(above_hmax, checked / 2) << above_hmax << " of " << checked;
}

// Eight trains through eight loops (`generate --mode route --loops 8 --trains 8`): each must
// cross the line's single-track segments, so each has a job on one of them, and the bound is
// the eight crossings in a row. Each train's positions are found in turn, with the lookup of the
// one before cleared: left set, a train's moves were read as another's and no train had a job.
TEST(OneMachine, EveryTrainOfARouteHasAJobOnTheLine) {
  railway::RouteParams params;
  params.loops = 8;
  params.trains = 8;
  const pddl::Domain domain = pddl::parse_domain_file(source_dir() + "/domains/railway/domain.pddl");
  const pddl::Problem problem = pddl::parse_problem_text(domain, railway::write_problem(railway::generate_route(params)));
  const ground::GroundTask task = ground::simplify(ground::ground(domain, problem));
  const std::optional<ground::GroundTask> complemented = solve::complement_negations(task);
  const ground::GroundTask& relaxed = complemented ? *complemented : task;
  const solve::EarliestTimes earliest = solve::earliest_times(relaxed, 1);
  const std::optional<solve::ResourceBound> bound = solve::resource_lower_bound(relaxed, earliest.happenings, 1);
  ASSERT_TRUE(bound);
  EXPECT_EQ(bound->jobs, 8U);
  EXPECT_EQ(bound->makespan, 606762);
  EXPECT_GT(bound->makespan, solve::makespan_lower_bound(relaxed, earliest).value_or(0));
}

// The job-shop bound on the random routes: never above a valid plan (the interleaving
// search's, validated here), and above the one-machine bound on some (trains that meet on the
// line wait on more than one of its segments).
TEST(JobShop, NeverExceedsAValidPlanOnRandomRoutes) {
  std::size_t raised = 0;
  for (const RandomRoute& r : planned_random_routes()) {
    const solve::EarliestTimes earliest = solve::earliest_times(r.relaxed(), 1);
    const std::int64_t known =
        std::max(solve::makespan_lower_bound(r.relaxed(), earliest).value_or(0),
                 solve::resource_lower_bound(r.relaxed(), earliest.happenings, 1).value_or(solve::ResourceBound{}).makespan);
    // Not capped by the plan: the relaxation's own optimum, to compare with the plan's makespan.
    const std::optional<solve::JobShopBound> shop =
        solve::job_shop_lower_bound(r.relaxed(), earliest.happenings, 1, known, solve::kNever, 30);
    if (!shop) continue;
    EXPECT_TRUE(shop->exact) << "seed " << r.seed;
    EXPECT_LE(shop->makespan, r.plan.makespan) << "seed " << r.seed;
    EXPECT_GT(shop->makespan, known) << "seed " << r.seed;
    ++raised;
  }
  EXPECT_GE(planned_random_routes().size(), 20U);
  EXPECT_GE(raised, 1U);
}

// Six trains through six loops (`generate --mode route`, seed 1): the job shop of the line's
// segments, each train's in the order of its way, lifts the one-machine bound of 415.052 to
// its own optimum (in about a second here).
TEST(JobShop, OrdersEachTrainsSegmentsAlongItsLine) {
  const railway::RouteParams params;  // 6 loops, 6 trains, seed 1
  const pddl::Domain domain = pddl::parse_domain_file(source_dir() + "/domains/railway/domain.pddl");
  const pddl::Problem problem = pddl::parse_problem_text(domain, railway::write_problem(railway::generate_route(params)));
  const ground::GroundTask task = ground::simplify(ground::ground(domain, problem));
  const std::optional<ground::GroundTask> complemented = solve::complement_negations(task);
  const ground::GroundTask& relaxed = complemented ? *complemented : task;
  const solve::EarliestTimes earliest = solve::earliest_times(relaxed, 1);
  const std::optional<solve::ResourceBound> one_machine = solve::resource_lower_bound(relaxed, earliest.happenings, 1);
  ASSERT_TRUE(one_machine);
  EXPECT_EQ(one_machine->makespan, 415052);
  const std::optional<solve::JobShopBound> shop =
      solve::job_shop_lower_bound(relaxed, earliest.happenings, 1, one_machine->makespan, solve::kNever, 120);
  ASSERT_TRUE(shop);
  EXPECT_TRUE(shop->exact);
  EXPECT_EQ(shop->makespan, 443239);
  EXPECT_EQ(shop->jobs % 6, 0U);  // every train a job on each segment
  EXPECT_GT(shop->precedences, shop->jobs);
  // Where a plan's makespan is the cap, the bisection stops there.
  const std::optional<solve::JobShopBound> capped =
      solve::job_shop_lower_bound(relaxed, earliest.happenings, 1, one_machine->makespan, 430000, 120);
  ASSERT_TRUE(capped);
  EXPECT_EQ(capped->makespan, 430000);
  EXPECT_TRUE(capped->exact);
}

// A truck two crossings from its goal: each crossing's start leaves its own 10 and the way on
// (an ε to read where it arrived, then 10 more); going back leaves the way back and on.
TEST(TimesToEnd, AMoveLeavesTheWayOnToItsObjectsGoal) {
  const char* domain = R"((define (domain hops) (:requirements :typing :durative-actions)
  (:types truck side)
  (:predicates (at ?t - truck ?s - side) (road ?a ?b - side))
  (:durative-action cross :parameters (?t - truck ?a ?b - side) :duration (= ?duration 10)
    :condition (and (at start (at ?t ?a)) (at start (road ?a ?b)))
    :effect (and (at start (not (at ?t ?a))) (at end (at ?t ?b))))))";
  const Grounded g = ground_text(domain, R"((define (problem p) (:domain hops)
    (:objects t1 - truck west mid east - side)
    (:init (at t1 west) (road west mid) (road mid west) (road mid east) (road east mid))
    (:goal (at t1 east))))");
  const IdVector<ground::HappeningId, std::int64_t> to_end = solve::times_to_end(g.task, 1);
  auto left = [&](const std::string& name, bool at_end) {
    for (const ground::ActionId a : g.task.actions.ids()) {
      if (ground::action_name(g.task, g.task.action(a)) == name) {
        return to_end[at_end ? g.task.action(a).end : g.task.action(a).start];
      }
    }
    ADD_FAILURE() << "no action " << name;
    return std::int64_t{-1};
  };
  EXPECT_EQ(left("(cross t1 west mid)", false), 20001);
  EXPECT_EQ(left("(cross t1 west mid)", true), 10001);
  EXPECT_EQ(left("(cross t1 mid east)", false), 10000);
  EXPECT_EQ(left("(cross t1 mid east)", true), 0);
  EXPECT_EQ(left("(cross t1 mid west)", false), 30002);
  EXPECT_EQ(left("(cross t1 east mid)", false), 20001);
  // The plan meets the first crossing's bound: 0 + 20.001.
  const solve::SolveResult r = solve_task(g);
  ASSERT_EQ(r.outcome, solve::Outcome::kPlan) << r.reason;
  EXPECT_EQ(r.plan.makespan, 20001);
}

// On the random routes no happening of a valid plan (the interleaving search's, validated
// here) is later than the makespan less its time to the end, and most moves have one.
TEST(TimesToEnd, NoValidPlanEndsSoonerOnRandomRoutes) {
  for (const RandomRoute& r : planned_random_routes()) {
    const IdVector<ground::HappeningId, std::int64_t> to_end = solve::times_to_end(r.task, 1);
    std::size_t bounded = 0;
    for (const solve::TimedStep& step : r.plan.steps) {
      const ground::GroundAction& action = r.task.action(step.action);
      EXPECT_LE(step.start + to_end[action.start], r.plan.makespan) << "seed " << r.seed << ", " << ground::action_name(r.task, action);
      EXPECT_LE(step.start + step.duration + to_end[action.end], r.plan.makespan) << "seed " << r.seed;
      if (to_end[action.start] > 0) ++bounded;
    }
    EXPECT_GE(2 * bounded, r.plan.steps.size()) << "seed " << r.seed;
  }
  EXPECT_GE(planned_random_routes().size(), 20U);
}

}  // namespace
}  // namespace dartplan::testing
