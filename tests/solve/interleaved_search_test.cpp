// The interleaving search: goal groups woven into one timeline. Every plan it makes must pass
// the validator as printed (it reasons about the timeline itself, so the validator is its
// judge), and where trains meet head-on it must beat running them one after another.

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "dartplan/ground/grounder.hpp"
#include "dartplan/ground/simplifier.hpp"
#include "dartplan/railway/generator.hpp"
#include "dartplan/railway/pddl_writer.hpp"
#include "dartplan/solve/plan_validation.hpp"
#include "dartplan/solve/sequential_search.hpp"
#include "solve/search/goal_groups.hpp"
#include "solve/search/group_focus.hpp"
#include "solve/search/interleaved_planner.hpp"
#include "support/pddl_fixtures.hpp"
#include "support/random_routes.hpp"

namespace dartplan::testing {
namespace {

struct Woven {
  pddl::Domain domain;
  pddl::Problem problem;
  ground::GroundTask task;
};

std::unique_ptr<Woven> load(const std::string& problem_text) {
  auto w = std::make_unique<Woven>();
  w->domain = pddl::parse_domain_file(source_dir() + "/domains/railway/domain.pddl");
  w->problem = pddl::parse_problem_text(w->domain, problem_text);
  w->task = ground::simplify(ground::ground(w->domain, w->problem));
  return w;
}

// The generated route of eight loops and eight trains each way, loaded.
std::unique_ptr<Woven> eight_trains_each_way_through_eight_loops() {
  railway::RouteParams params;
  params.loops = 8;
  params.trains = 8;
  return load(railway::write_problem(railway::generate_route(params)));
}

// The same solo plans, one for each of `groups` groups, action for action.
void expect_same_solo_plans(const std::optional<std::vector<solve::SequentialPlan>>& a,
                            const std::optional<std::vector<solve::SequentialPlan>>& b, std::size_t groups) {
  ASSERT_TRUE(a && b);
  ASSERT_EQ(a->size(), groups);
  ASSERT_EQ(b->size(), groups);
  for (std::size_t g = 0; g < groups; ++g) EXPECT_EQ((*a)[g].actions, (*b)[g].actions) << "group " << g;
}

// The same plan, step for step.
void expect_same_steps(const solve::TimedPlan& a, const solve::TimedPlan& b) {
  EXPECT_EQ(a.makespan, b.makespan);
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (std::size_t i = 0; i < a.steps.size(); ++i) {
    EXPECT_EQ(a.steps[i].action, b.steps[i].action) << "step " << i;
    EXPECT_EQ(a.steps[i].start, b.steps[i].start) << "step " << i;
  }
}

// No time limit in effect (10 minutes): what the search finds does not depend on the machine.
const solve::SequentialSearchLimits kGenerous{600, 2'000'000, nullptr};

// On the random routes (support/random_routes.hpp) every plan the interleaving search makes is
// valid as printed.
TEST(InterleavedSearch, EveryPlanOnRandomRoutesIsValid) {
  std::size_t woven = 0;
  for (std::uint64_t seed = 1; seed <= 24; ++seed) {
    const auto w = load(random_route_problem(seed));
    const std::optional<solve::TimedPlan> plan = solve::find_interleaved_plan(w->task, 1, kGenerous);
    if (!plan) continue;
    ++woven;
    const std::string problem = solve::validating_checker(w->domain, w->problem, w->task, Rational(1, 1000))(*plan);
    EXPECT_EQ(problem, "") << "seed " << seed;
  }
  EXPECT_GE(woven, 20U);
}

// Two trains head-on through three loops: woven, the second one waits at a loop for the first
// instead of starting when the first has arrived.
TEST(InterleavedSearch, TrainsMeetingHeadOnPassAtALoop) {
  railway::RouteParams params;
  params.loops = 3;
  params.trains = 2;
  const auto w = load(railway::write_problem(railway::generate_route(params)));
  const auto order = solve::find_sequential_plan(w->task, kGenerous);
  ASSERT_TRUE(order);
  const solve::TimedPlan sequential = solve::earliest_schedule(w->task, *order, 1);
  const std::optional<solve::TimedPlan> woven = solve::find_interleaved_plan(w->task, 1, kGenerous);
  ASSERT_TRUE(woven);
  EXPECT_LT(woven->makespan * 4, sequential.makespan * 3) << woven->makespan << " vs " << sequential.makespan;
}

// Eight trains each way through eight loops: a train that cannot cross the opposing ones
// already on the line waits at its depot until one of them is through, and then follows the
// trains of its own direction, instead of starting after everything. Measured: 1585.4 when a
// train that could not weave in from the start went after everything, 1156.6 now (lower bound
// 606.8).
TEST(InterleavedSearch, ATrainThatCannotCrossWaitsForTheOpposingOnesInsteadOfGoingLast) {
  const auto w = eight_trains_each_way_through_eight_loops();
  const std::optional<solve::TimedPlan> woven = solve::find_interleaved_plan(w->task, 1, kGenerous);
  ASSERT_TRUE(woven);
  EXPECT_EQ(solve::validating_checker(w->domain, w->problem, w->task, Rational(1, 1000))(*woven), "");
  EXPECT_LT(woven->makespan, 1'300'000) << woven->makespan;
}

// Sharing the clock among the groups changes nothing where the time is ample: eight trains each
// way through eight loops, some of which cannot weave in from the start and spend their first
// try's expansions failing, are planned step for step as without it when ten minutes are left.
TEST(InterleavedSearch, SharingAnAmpleClockChangesNoPlan) {
  const auto w = eight_trains_each_way_through_eight_loops();
  const std::vector<solve::search::ObjectGroup> groups = solve::search::goal_groups(w->task, w->task.goal.front());
  solve::search::InterleaveLimits alone{600, 3000};
  solve::search::InterleaveLimits shared = alone;
  shared.share_the_clock = true;
  const std::optional<solve::TimedPlan> own = solve::search::interleaved_plan(w->task, groups, 1, alone);
  const std::optional<solve::TimedPlan> paced = solve::search::interleaved_plan(w->task, groups, 1, shared);
  ASSERT_TRUE(own && paced);
  expect_same_steps(*own, *paced);
}

// Where the clock strikes while a group tries to weave in, the order still gets its plan: that
// group and every one after it go after everything, in the grace. With no time at all but the
// grace, eight trains each way through eight loops are planned one after another, validly.
// (The last resort after everything had the clock without the grace: disrupted VL3 p191 of the
// paper suite lost its whole first order in 2 of 3 runs, with 2-4 trains left to place.)
TEST(InterleavedSearch, AClockThatStrikesWhileWeavingLeavesTheGroupsAfterEverythingInTheGrace) {
  const auto w = eight_trains_each_way_through_eight_loops();
  const std::vector<solve::search::ObjectGroup> groups = solve::search::goal_groups(w->task, w->task.goal.front());
  bool cut_short = false;
  solve::search::InterleaveLimits limits{0, 3000};
  limits.share_the_clock = true;
  limits.grace_seconds = 600;
  limits.cut_short = &cut_short;
  const std::optional<solve::TimedPlan> plan = solve::search::interleaved_plan(w->task, groups, 1, limits);
  ASSERT_TRUE(plan);
  EXPECT_TRUE(cut_short);
  EXPECT_EQ(solve::validating_checker(w->domain, w->problem, w->task, Rational(1, 1000))(*plan), "");
}

// Every group placed after everything and moved back to where it is clear (the random routes of
// support/random_routes.hpp, with no time but the grace): every plan valid as printed.
TEST(InterleavedSearch, EveryPlanOfGroupsMovedBackFromAfterEverythingIsValid) {
  std::size_t planned = 0;
  for (std::uint64_t seed = 1; seed <= 24; ++seed) {
    const auto w = load(random_route_problem(seed));
    const std::vector<solve::search::ObjectGroup> groups = solve::search::goal_groups(w->task, w->task.goal.front());
    if (groups.size() < 2) continue;
    solve::search::InterleaveLimits limits{0, 3000};
    limits.share_the_clock = true;
    limits.grace_seconds = 600;
    const std::optional<solve::TimedPlan> plan = solve::search::interleaved_plan(w->task, groups, 1, limits);
    if (!plan) continue;
    ++planned;
    EXPECT_EQ(solve::validating_checker(w->domain, w->problem, w->task, Rational(1, 1000))(*plan), "") << "seed " << seed;
  }
  EXPECT_GE(planned, 20U);
}

// A group placed after everything moves back to where it is clear of everything placed, a
// stretch at a time: with no time but the grace, every group goes after everything; car b, on a
// lane of its own, then starts at 0 beside a, and c, behind a on a's lane, moves to each place
// an ε after a has left it, not after a's whole way.
TEST(InterleavedSearch, AGroupPlacedAfterEverythingStartsWhereNothingPlacedTouchesWhatItDoes) {
  const pddl::Domain domain = pddl::parse_domain_text(R"((define (domain lanes) (:requirements :typing :durative-actions)
  (:types car place)
  (:predicates (at ?c - car ?p - place) (free ?p - place) (next ?p ?q - place))
  (:durative-action move :parameters (?c - car ?p ?q - place) :duration (= ?duration 1)
    :condition (and (at start (at ?c ?p)) (at start (free ?q)) (over all (next ?p ?q)))
    :effect (and (at start (not (at ?c ?p))) (at start (not (free ?q))) (at end (at ?c ?q)) (at end (free ?p))))))");
  const pddl::Problem problem = pddl::parse_problem_text(domain, R"((define (problem p) (:domain lanes)
  (:objects a b c - car p0 p1 p2 p3 q0 q1 q2 - place)
  (:init (at c p0) (at a p1) (at b q0) (free p2) (free p3) (free q1) (free q2)
    (next p0 p1) (next p1 p2) (next p2 p3) (next q0 q1) (next q1 q2))
  (:goal (and (at a p3) (at b q2) (at c p2)))))");
  const ground::GroundTask task = ground::simplify(ground::ground(domain, problem));
  const std::vector<solve::search::ObjectGroup> groups = solve::search::goal_groups(task, task.goal.front());
  ASSERT_EQ(groups.size(), 3U);
  solve::search::InterleaveLimits limits{0, 3000};
  limits.share_the_clock = true;
  limits.grace_seconds = 600;
  const std::optional<solve::TimedPlan> plan = solve::search::interleaved_plan(task, groups, 1, limits);
  ASSERT_TRUE(plan);
  EXPECT_EQ(solve::validating_checker(domain, problem, task, Rational(1, 1000))(*plan), "") << solve::plan_text(task, *plan);
  // a and b from 0 to 2.001; c onto p1 from 1.001 (a left it at 1), onto p2 from 2.002, to 3.002.
  EXPECT_EQ(plan->makespan, 3002) << solve::plan_text(task, *plan);
}

// A second thread changes no plan: eight trains each way through eight loops (some weave in
// only from a later start, tried beside their first try; others from the start, where the later
// starts are abandoned) are planned step for step as on one thread, and so are the solo plans.
TEST(InterleavedSearch, ASecondThreadChangesNoPlan) {
  const auto w = eight_trains_each_way_through_eight_loops();
  const std::vector<solve::search::ObjectGroup> groups = solve::search::goal_groups(w->task, w->task.goal.front());
  solve::search::InterleaveLimits one{600, 3000};
  solve::search::InterleaveLimits two = one;
  two.two_threads = true;
  const std::optional<solve::TimedPlan> alone = solve::search::interleaved_plan(w->task, groups, 1, one);
  const std::optional<solve::TimedPlan> beside = solve::search::interleaved_plan(w->task, groups, 1, two);
  ASSERT_TRUE(alone && beside);
  expect_same_steps(*alone, *beside);
  expect_same_solo_plans(solve::search::solo_plans(w->task, groups, 1, one), solve::search::solo_plans(w->task, groups, 1, two),
                         groups.size());
}

// The searches stop by work, not by the clock: with ten minutes of cap, a tiny work budget ends
// the search without the cap striking, the default budget gives the same plan twice, and only a
// cap of zero reports that the clock decided.
TEST(SearchBudget, WorkDecidesAndTheClockOnlyCaps) {
  railway::RouteParams params;
  params.loops = 4;
  params.trains = 4;
  params.seed = 2;
  const auto w = load(railway::write_problem(railway::generate_route(params)));
  bool cut_short = false;
  solve::SequentialSearchLimits limits{600, 2'000'000, nullptr, solve::SequentialSearchLimits::kDefaultSearchWork, &cut_short};
  const std::optional<solve::TimedPlan> first = solve::find_interleaved_plan(w->task, 1, limits);
  const std::optional<solve::TimedPlan> second = solve::find_interleaved_plan(w->task, 1, limits);
  ASSERT_TRUE(first && second);
  EXPECT_FALSE(cut_short);
  EXPECT_EQ(first->makespan, second->makespan);
  ASSERT_EQ(first->steps.size(), second->steps.size());
  for (std::size_t i = 0; i < first->steps.size(); ++i) {
    EXPECT_EQ(first->steps[i].action, second->steps[i].action);
    EXPECT_EQ(first->steps[i].start, second->steps[i].start);
  }

  limits.work = 1000;  // less than one state of this task
  EXPECT_FALSE(solve::find_sequential_plan(w->task, limits));
  EXPECT_FALSE(cut_short);

  limits.work = solve::SequentialSearchLimits::kDefaultSearchWork;
  limits.seconds = 0;
  (void)solve::find_sequential_plan(w->task, limits);
  EXPECT_TRUE(cut_short);
}

}  // namespace
}  // namespace dartplan::testing

namespace dartplan::testing {
namespace {

// The set-up shared by a weave's orders and solo plans and by the repairs is only read: eight
// trains each way through eight loops are planned step for step as with a set-up of their own,
// in two orders one after the other on one set-up, and so are the solo plans.
TEST(InterleavedSearch, ASharedSetUpChangesNoPlan) {
  const auto w = eight_trains_each_way_through_eight_loops();
  const std::vector<solve::search::ObjectGroup> groups = solve::search::goal_groups(w->task, w->task.goal.front());
  std::vector<solve::search::ObjectGroup> reversed(groups.rbegin(), groups.rend());
  const solve::search::InterleaveLimits limits{600, 3000};
  const solve::search::WeaveBasis shared(w->task, groups, 1);
  const auto solo_shared = solve::search::solo_plans(shared, groups, limits);
  const std::optional<solve::TimedPlan> forward = solve::search::interleaved_plan(shared, groups, limits);
  const std::optional<solve::TimedPlan> backward = solve::search::interleaved_plan(shared, reversed, limits);
  const std::optional<solve::TimedPlan> forward_again = solve::search::interleaved_plan(shared, groups, limits);
  const std::optional<solve::TimedPlan> forward_own = solve::search::interleaved_plan(w->task, groups, 1, limits);
  const std::optional<solve::TimedPlan> backward_own = solve::search::interleaved_plan(w->task, reversed, 1, limits);
  ASSERT_TRUE(forward && backward && forward_again && forward_own && backward_own);
  expect_same_steps(*forward, *forward_own);
  expect_same_steps(*backward, *backward_own);
  expect_same_steps(*forward, *forward_again);
  expect_same_solo_plans(solo_shared, solve::search::solo_plans(w->task, groups, 1, limits), groups.size());
}

// The weave hurries (places the groups left after everything) only where they would not fit in
// the time left at the pace measured so far, with a half to spare; the first groups placed
// after everything, on a line still empty, do not make it trust their pace at once.
TEST(GroupPace, HurriesOnlyWhereTheGroupsLeftWouldNotFit) {
  solve::search::GroupPace pace;
  EXPECT_FALSE(pace.must_hurry(0.001, 100)) << "nothing measured yet";
  for (int i = 0; i < 10; ++i) pace.record(0.4, false);
  // After everything, reckoned at half a woven group's 0.4 s: 10 groups need 3 s with the margin.
  EXPECT_FALSE(pace.must_hurry(3.1, 10));
  EXPECT_TRUE(pace.must_hurry(2.9, 10));
  // One quick group after everything moves the reckoning a fifth of the way: (0.01 + 4 x 0.2) / 5.
  pace.record(0.01, true);
  EXPECT_TRUE(pace.must_hurry(2.4, 10));
  EXPECT_FALSE(pace.must_hurry(2.5, 10));
  // Many at 0.05 s: (40 x 0.05 + 0.01 + 0.8) / 45, about 0.062 s each.
  for (int i = 0; i < 40; ++i) pace.record(0.05, true);
  EXPECT_FALSE(pace.must_hurry(1.0, 10));
  EXPECT_TRUE(pace.must_hurry(0.9, 10));
}

// A group whose way is shut by one not planned yet (which stays where it is until its turn)
// goes after it: car a, behind car b on a one-lane road, is planned first; it cannot pass b,
// so it waits in the queue while b drives off, and then follows.
TEST(InterleavedSearch, AGroupBlockedByOneNotPlannedYetGoesAfterIt) {
  const pddl::Domain domain = pddl::parse_domain_text(R"((define (domain lane) (:requirements :typing :durative-actions)
  (:types car place)
  (:predicates (at ?c - car ?p - place) (free ?p - place) (next ?p ?q - place))
  (:durative-action drive :parameters (?c - car ?p ?q - place) :duration (= ?duration 3)
    :condition (and (at start (at ?c ?p)) (at start (free ?q)) (over all (next ?p ?q)))
    :effect (and (at start (not (at ?c ?p))) (at start (not (free ?q))) (at end (at ?c ?q)) (at end (free ?p))))))");
  const pddl::Problem problem = pddl::parse_problem_text(domain, R"((define (problem p) (:domain lane)
  (:objects a b - car p0 p1 p2 p3 p4 - place)
  (:init (at a p0) (at b p1) (free p2) (free p3) (free p4) (next p0 p1) (next p1 p2) (next p2 p3) (next p3 p4))
  (:goal (and (at a p3) (at b p4)))))");
  const ground::GroundTask task = ground::simplify(ground::ground(domain, problem));
  const std::vector<solve::search::ObjectGroup> groups = solve::search::goal_groups(task, task.goal.front());
  ASSERT_EQ(groups.size(), 2U);
  ASSERT_EQ(task.problem->objects[groups.front().object->index()].name, "a");
  const std::optional<solve::TimedPlan> plan = solve::search::interleaved_plan(task, groups, 1, {600, 3000});
  ASSERT_TRUE(plan);
  EXPECT_EQ(solve::validating_checker(domain, problem, task, Rational(1, 1000))(*plan), "") << solve::plan_text(task, *plan);
}

// Required concurrency, as in IPC 2011 match-cellar: a fuse is mended only while a match burns
// (over all), one at a time (the hand), and a match burns 5 for two mends of 2. The sequential
// search cannot do it (a match has burnt out when its action ends); the interleaving search
// weaves each mend into a burning match, or lights the next one after everything.
TEST(InterleavedSearch, MendsFusesWhileAMatchBurns) {
  const pddl::Domain domain = pddl::parse_domain_text(R"((define (domain cellar) (:requirements :typing :durative-actions)
  (:types match fuse)
  (:predicates (handfree) (unused ?m - match) (mended ?f - fuse) (light ?m - match))
  (:durative-action light_match :parameters (?m - match) :duration (= ?duration 5)
    :condition (at start (unused ?m))
    :effect (and (at start (not (unused ?m))) (at start (light ?m)) (at end (not (light ?m)))))
  (:durative-action mend_fuse :parameters (?f - fuse ?m - match) :duration (= ?duration 2)
    :condition (and (at start (handfree)) (over all (light ?m)))
    :effect (and (at start (not (handfree))) (at end (mended ?f)) (at end (handfree))))))");
  const pddl::Problem problem = pddl::parse_problem_text(domain, R"((define (problem p) (:domain cellar)
  (:objects m0 m1 m2 - match f0 f1 f2 f3 f4 f5 - fuse)
  (:init (handfree) (unused m0) (unused m1) (unused m2))
  (:goal (and (mended f0) (mended f1) (mended f2) (mended f3) (mended f4) (mended f5)))))");
  const ground::GroundTask task = ground::simplify(ground::ground(domain, problem));
  EXPECT_FALSE(solve::find_sequential_plan(task, kGenerous));
  const std::optional<solve::TimedPlan> plan = solve::find_interleaved_plan(task, 1, kGenerous);
  ASSERT_TRUE(plan);
  EXPECT_EQ(solve::validating_checker(domain, problem, task, Rational(1, 1000))(*plan), "") << solve::plan_text(task, *plan);
  // Three matches, two mends each: no more than 3 matches x 5 plus the gaps.
  EXPECT_LE(plan->makespan, 15100);
}

// Goals about objects no action takes as an argument (constants in the effects): each group has
// no action of its own, so it plans with the shared ones, whatever objects they are about.
TEST(InterleavedSearch, AGroupWithoutActionsOfItsOwnUsesTheSharedOnes) {
  const pddl::Domain domain = pddl::parse_domain_text(R"((define (domain lamps) (:requirements :typing :durative-actions)
  (:types lamp switch)
  (:constants l1 l2 - lamp)
  (:predicates (lit ?l - lamp) (works ?s - switch))
  (:durative-action press_one :parameters (?s - switch) :duration (= ?duration 2)
    :condition (at start (works ?s)) :effect (at end (lit l1)))
  (:durative-action press_two :parameters (?s - switch) :duration (= ?duration 3)
    :condition (at start (works ?s)) :effect (at end (lit l2)))))");
  const pddl::Problem problem = pddl::parse_problem_text(domain, R"((define (problem p) (:domain lamps)
  (:objects s1 - switch) (:init (works s1)) (:goal (and (lit l1) (lit l2)))))");
  const ground::GroundTask task = ground::simplify(ground::ground(domain, problem));
  const std::optional<solve::TimedPlan> plan = solve::find_interleaved_plan(task, 1, kGenerous);
  ASSERT_TRUE(plan);
  EXPECT_EQ(solve::validating_checker(domain, problem, task, Rational(1, 1000))(*plan), "") << solve::plan_text(task, *plan);
}

// Tugs tow a car along a line of places. The electric tug is nearest but has one charge, too
// little for the two drives to the car; the diesel ones are farther and can. The relaxation
// ignores the spent charge, so the car's relaxed plan uses the electric tug. 350 places: the
// group has 4188 actions, enough for the focus (group_focus.hpp).
struct TowingLine {
  pddl::Domain domain;
  pddl::Problem problem;
  ground::GroundTask task;
};

std::unique_ptr<TowingLine> towing_line() {
  constexpr int kPlaces = 350;
  auto w = std::make_unique<TowingLine>();
  w->domain = pddl::parse_domain_text(R"((define (domain tugs) (:requirements :typing :durative-actions)
  (:types tug car place)
  (:predicates (tug-at ?t - tug ?p - place) (car-at ?c - car ?p - place) (road ?p ?q - place) (diesel ?t - tug)
               (charged ?t - tug))
  (:durative-action drive :parameters (?t - tug ?p ?q - place) :duration (= ?duration 1)
    :condition (and (at start (tug-at ?t ?p)) (at start (diesel ?t)) (over all (road ?p ?q)))
    :effect (and (at start (not (tug-at ?t ?p))) (at end (tug-at ?t ?q))))
  (:durative-action drive-electric :parameters (?t - tug ?p ?q - place) :duration (= ?duration 1)
    :condition (and (at start (tug-at ?t ?p)) (at start (charged ?t)) (over all (road ?p ?q)))
    :effect (and (at start (not (tug-at ?t ?p))) (at start (not (charged ?t))) (at end (tug-at ?t ?q))))
  (:durative-action tow :parameters (?t - tug ?c - car ?p ?q - place) :duration (= ?duration 2)
    :condition (and (at start (tug-at ?t ?p)) (at start (car-at ?c ?p)) (over all (road ?p ?q)))
    :effect (and (at start (not (tug-at ?t ?p))) (at start (not (car-at ?c ?p))) (at end (tug-at ?t ?q))
                 (at end (car-at ?c ?q))))))");
  std::string objects;
  std::string roads;
  for (int p = 0; p < kPlaces; ++p) {
    objects += " p" + std::to_string(p);
    if (p + 1 < kPlaces) {
      const std::string a = "p" + std::to_string(p), b = "p" + std::to_string(p + 1);
      roads += " (road " + a + " " + b + ") (road " + b + " " + a + ")";
    }
  }
  w->problem = pddl::parse_problem_text(w->domain, "(define (problem p) (:domain tugs) (:objects electric diesel1 diesel2 - tug c - car" +
                                                       objects + " - place) (:init (tug-at electric p1) (charged electric)" +
                                                       " (tug-at diesel1 p0) (diesel diesel1) (tug-at diesel2 p0) (diesel diesel2) (car-at c p3)" +
                                                       roads + ") (:goal (car-at c p6)))");
  w->task = ground::simplify(ground::ground(w->domain, w->problem));
  return w;
}

bool mentions(const ground::GroundTask& task, ground::ActionId a, const std::string& object) {
  const std::vector<pddl::ObjectId>& args = task.action(a).args;
  return std::any_of(args.begin(), args.end(), [&](pddl::ObjectId o) { return task.problem->objects[o.index()].name == object; });
}

// The car's group without the tugs its relaxed plan does not use: the diesel ones.
TEST(GroupFocus, LeavesOutTheHeavyObjectsTheRelaxedPlanDoesNotUse) {
  const auto w = towing_line();
  const std::vector<solve::search::ObjectGroup> groups = solve::search::goal_groups(w->task, w->task.goal.front());
  ASSERT_EQ(groups.size(), 1U);
  const solve::search::MacroTask macros(w->task);
  ASSERT_GE(macros.macros().size(), 4096U);
  const std::vector<ground::ActionId> focus =
      solve::search::focused_actions(macros, *groups.front().object, groups.front().goals, macros.initial_state());
  ASSERT_FALSE(focus.empty());
  EXPECT_EQ(focus.size(), macros.macros().size() / 3);  // one tug of three, every place
  for (const ground::ActionId a : focus) {
    EXPECT_TRUE(mentions(w->task, a, "electric")) << ground::action_name(w->task, w->task.action(a));
  }
}

// Where the focused actions cannot reach the goal (the electric tug runs flat on the way), the
// group still gets a plan with every action: a diesel tug's.
TEST(InterleavedSearch, AFocusThatFailsWidensToEveryAction) {
  const auto w = towing_line();
  const std::vector<solve::search::ObjectGroup> groups = solve::search::goal_groups(w->task, w->task.goal.front());
  const std::optional<solve::TimedPlan> plan = solve::search::interleaved_plan(w->task, groups, 1, {600, 3000});
  ASSERT_TRUE(plan);
  EXPECT_EQ(solve::validating_checker(w->domain, w->problem, w->task, Rational(1, 1000))(*plan), "")
      << solve::plan_text(w->task, *plan);
  EXPECT_TRUE(std::any_of(plan->steps.begin(), plan->steps.end(),
                          [&](const solve::TimedStep& s) { return mentions(w->task, s.action, "diesel1") || mentions(w->task, s.action, "diesel2"); }));
  const auto solo = solve::search::solo_plans(w->task, groups, 1, {600, 3000});
  ASSERT_TRUE(solo);
}

// A shuttle must clear the exit before a blocker takes it at 13. Straight from home it reaches
// the junction (free from 11) 1.8 after entering it, too late; through the side track, where it
// can go at once, 1.4 after: in time. Both ways enter the junction at the same time and leave
// the same state, so a search that keeps, per state, only the earliest start of the last
// action drops whichever it meets second, the side way here (the straight one is met first,
// when the node at home is expanded): then it finds no plan.
TEST(InterleavedSearch, KeepsTheWayThatArrivesEarlierThoughItsLastStepStartsAsLate) {
  const pddl::Domain domain = pddl::parse_domain_text(R"((define (domain shuttle)
  (:requirements :typing :durative-actions :numeric-fluents)
  (:types vehicle place)
  (:predicates (at ?v - vehicle ?p - place) (free ?p - place) (link ?p ?q - place))
  (:functions (length ?p ?q - place))
  (:durative-action move :parameters (?v - vehicle ?p ?q - place) :duration (= ?duration (length ?p ?q))
    :condition (and (at start (at ?v ?p)) (at start (free ?q)) (over all (link ?p ?q)))
    :effect (and (at start (not (at ?v ?p))) (at start (not (free ?q))) (at end (at ?v ?q)) (at end (free ?p))))))");
  std::string init = "(at shuttle depot) (at blocker junction) (free home) (free side) (free park) (free exit) (free far)";
  for (const auto& [from, to, length] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"depot", "home", "0.2"}, {"home", "junction", "1.8"}, {"home", "side", "0.5"}, {"side", "junction", "1.4"}, {"junction", "exit", "0.1"},
           {"exit", "far", "0.1"}, {"junction", "park", "1"}, {"park", "exit", "0.5"}}) {
    init += " (link " + from + " " + to + ") (= (length " + from + " " + to + ") " + length + ")";
  }
  const pddl::Problem problem = pddl::parse_problem_text(
      domain, "(define (problem p) (:domain shuttle) (:objects shuttle blocker - vehicle depot home side junction park exit far - place)"
              " (:init " + init + ") (:goal (and (at shuttle far) (at blocker exit))))");
  const ground::GroundTask task = ground::simplify(ground::ground(domain, problem));
  auto action = [&](const std::string& name) {
    for (const ground::ActionId a : task.actions.ids()) {
      if (ground::action_name(task, task.action(a)) == name) return a;
    }
    ADD_FAILURE() << "no action " << name;
    return ground::ActionId{};
  };
  const std::vector<solve::TimedStep> blocker = {{action("(move blocker junction park)"), 10'000, 1'000},
                                                 {action("(move blocker park exit)"), 13'000, 500}};
  const std::vector<solve::search::ObjectGroup> groups = solve::search::goal_groups(task, task.goal.front());
  ASSERT_EQ(groups.size(), 2U);
  const std::size_t shuttle = task.problem->objects[groups[0].object->index()].name == "shuttle" ? 0 : 1;
  const std::optional<solve::TimedPlan> plan = solve::search::repaired_plan(task, groups, blocker, {shuttle}, 1, {600, 3000});
  ASSERT_TRUE(plan);
  EXPECT_EQ(solve::validating_checker(domain, problem, task, Rational(1, 1000))(*plan), "") << solve::plan_text(task, *plan);
  EXPECT_TRUE(std::any_of(plan->steps.begin(), plan->steps.end(),
                          [&](const solve::TimedStep& s) { return s.action == action("(move shuttle side junction)"); }))
      << solve::plan_text(task, *plan);
}

// IPC 2004 satellite with time windows: images are sent only while an antenna sees the
// satellite (timed literals). The whole goal as one group needs more expansions than a group's
// per goal literal on instances 4 and 5; the doubling after every order failed finds both.
TEST(InterleavedSearch, SendsEveryImageWithinTheWindowsOfIpcSatellite) {
  if (shared_dir().empty()) GTEST_SKIP() << "../shared is absent";
  const std::string dir = shared_dir() + "/benchmarks/ipc/ipc-2004-satellite-time-time-windows-strips/";
  const pddl::Domain domain = pddl::parse_domain_file(dir + "domain.pddl");
  for (const int instance : {4, 5}) {
    const pddl::Problem problem = pddl::parse_problem_file(domain, dir + "instances/instance-" + std::to_string(instance) + ".pddl");
    const ground::GroundTask task = ground::simplify(ground::ground(domain, problem));
    const std::optional<solve::TimedPlan> plan = solve::find_interleaved_plan(task, 1, kGenerous);
    ASSERT_TRUE(plan) << "instance " << instance;
    EXPECT_EQ(solve::validating_checker(domain, problem, task, Rational(1, 1000))(*plan), "") << solve::plan_text(task, *plan);
  }
}

}  // namespace
}  // namespace dartplan::testing
