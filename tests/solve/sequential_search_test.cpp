// The quick sequential search: its plans are validated as printed, it drops what the goal does
// not need, runs an action inside another where only that gives what it needs, and finds
// nothing where actions must overlap otherwise.

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <string>

#include "dartplan/ground/grounder.hpp"
#include "dartplan/ground/simplifier.hpp"
#include "dartplan/solve/plan_validation.hpp"
#include "dartplan/solve/sequential_search.hpp"
#include "support/pddl_fixtures.hpp"

namespace dartplan::testing {
namespace {

struct Searched {
  pddl::Domain domain;
  pddl::Problem problem;
  ground::GroundTask task;
  std::optional<solve::SequentialPlan> actions;
};

Searched search(pddl::Domain domain, const std::string& problem_text, const std::string& problem_path = "") {
  Searched s{std::move(domain), {}, {}, {}};
  s.problem = problem_path.empty() ? pddl::parse_problem_text(s.domain, problem_text)
                                   : pddl::parse_problem_file(s.domain, problem_path);
  s.task = ground::simplify(ground::ground(s.domain, s.problem));
  s.actions = solve::find_sequential_plan(s.task, {});
  return s;
}

std::string validate(const Searched& s) {
  const solve::TimedPlan plan = solve::earliest_schedule(s.task, *s.actions, 1);
  return solve::validating_checker(s.domain, s.problem, s.task, Rational(1, 1000))(plan);
}

TEST(SequentialSearch, FindsAChainInOrderOneAfterAnother) {
  const Searched s = search(pddl::parse_domain_text(R"((define (domain chain) (:requirements :durative-actions)
  (:predicates (a) (b) (c) (noise))
  (:durative-action do-a :parameters () :duration (= ?duration 2) :condition () :effect (at end (a)))
  (:durative-action do-b :parameters () :duration (= ?duration 3) :condition (at start (a)) :effect (at end (b)))
  (:durative-action do-c :parameters () :duration (= ?duration 4) :condition (at start (b)) :effect (at end (c)))
  (:durative-action make-noise :parameters () :duration (= ?duration 1) :condition () :effect (at end (noise)))))"),
                            "(define (problem p) (:domain chain) (:init) (:goal (c)))");
  ASSERT_TRUE(s.actions);
  ASSERT_EQ(s.actions->actions.size(), 3U);  // nothing the goal does not need
  EXPECT_EQ(ground::action_name(s.task, s.task.action(s.actions->actions.back())), "(do-c)");
  const solve::TimedPlan plan = solve::earliest_schedule(s.task, *s.actions, 1);
  EXPECT_EQ(plan.makespan, 9002);  // each waits for the one before: 2 + 3 + 4 seconds and two ε gaps
  EXPECT_EQ(validate(s), "");
}

TEST(SequentialSearch, SchedulesWhatDoesNotInterfereAtOnce) {
  const Searched s = search(pddl::parse_domain_text(R"((define (domain agents) (:requirements :typing :durative-actions)
  (:types robot)
  (:predicates (idle ?r - robot) (done ?r - robot) (free))
  (:durative-action work :parameters (?r - robot) :duration (= ?duration 5)
    :condition (at start (idle ?r)) :effect (and (at start (not (idle ?r))) (at end (done ?r))))
  (:durative-action tidy :parameters (?r - robot) :duration (= ?duration 1)
    :condition (and (at start (done ?r)) (at start (free))) :effect (and (at start (not (free))) (at end (free))))))"),
                            "(define (problem p) (:domain agents) (:objects r1 r2 r3 - robot)"
                            " (:init (idle r1) (idle r2) (idle r3) (free)) (:goal (and (done r1) (done r2) (done r3))))");
  ASSERT_TRUE(s.actions);
  const solve::TimedPlan plan = solve::earliest_schedule(s.task, *s.actions, 1);
  EXPECT_EQ(plan.makespan, 5000);  // the three robots work together, not one after another
  EXPECT_EQ(validate(s), "");
}

// Mending needs the match burning throughout, and the match goes out at its own end: the
// light only ever holds while a match burns, so mending runs inside lighting (an envelope).
const char* const kMatchDomain = R"((define (domain match) (:requirements :durative-actions)
  (:predicates (unused) (light) (handfree) (mended))
  (:durative-action light-match :parameters () :duration (= ?duration 8) :condition (at start (unused))
    :effect (and (at start (not (unused))) (at start (light)) (at end (not (light)))))
  (:durative-action mend :parameters () :duration (= ?duration MEND)
    :condition (and (at start (handfree)) (over all (light)))
    :effect (and (at start (not (handfree))) (at end (handfree)) (at end (mended))))))";

std::string match_domain(const std::string& mend) {
  std::string text = kMatchDomain;
  text.replace(text.find("MEND"), 4, mend);
  return text;
}

TEST(SequentialSearch, RunsAnActionInsideTheOneWhoseStartGivesWhatItNeeds) {
  const Searched s = search(pddl::parse_domain_text(match_domain("5")),
                            "(define (problem p) (:domain match) (:init (unused) (handfree)) (:goal (mended)))");
  ASSERT_TRUE(s.actions);
  ASSERT_EQ(s.actions->actions.size(), 2U);
  EXPECT_TRUE(s.actions->inside(1));
  EXPECT_EQ(validate(s), "");
  const solve::TimedPlan plan = solve::earliest_schedule(s.task, *s.actions, 1);
  EXPECT_EQ(plan.makespan, 8000);  // the match burns 0..8, mending 0.001..5.001
  EXPECT_EQ(solve::plan_text(s.task, plan), "0.000: (light-match) [8.000]\n0.001: (mend) [5.000]\n");
}

TEST(SequentialSearch, FindsNothingWhereActionsMustOverlapLongerThanAnEnvelopeAllows) {
  // Mending as long as the match burns cannot fit inside it with an ε on each side.
  const Searched s = search(pddl::parse_domain_text(match_domain("8")),
                            "(define (problem p) (:domain match) (:init (unused) (handfree)) (:goal (mended)))");
  EXPECT_FALSE(s.actions);
}

// Fluents are part of the search's state: energy runs out after one road, so the robot must
// recharge, for as long as its energy then needs, before the second.
TEST(SequentialSearch, RechargesForAsLongAsTheEnergyItStartsWithNeeds) {
  const std::string root = source_dir();
  const Searched s = search(pddl::parse_domain_file(root + "/tests/fixtures/solve/recharge-domain.pddl"), "",
                            root + "/tests/fixtures/solve/recharge-problem.pddl");
  ASSERT_TRUE(s.actions);
  EXPECT_EQ(validate(s), "");
  const solve::TimedPlan plan = solve::earliest_schedule(s.task, *s.actions, 1);
  std::map<std::string, std::int64_t> durations;
  for (const solve::TimedStep& step : plan.steps) durations[ground::action_name(s.task, s.task.action(step.action))] = step.duration;
  // Recharging at b from 1 to 10 at rate 2 takes 4.5; at a, from 7, 1.5 (and b again from 4, 3).
  ASSERT_EQ(durations.count("(recharge r b)"), 1U) << solve::plan_text(s.task, plan);
  if (durations.count("(recharge r a)") == 0) {
    EXPECT_EQ(durations["(recharge r b)"], 4500);
    EXPECT_EQ(plan.makespan, 8502);  // move, ε, recharge, ε, move
  } else {
    EXPECT_EQ(durations["(recharge r a)"], 1500);
    EXPECT_EQ(durations["(recharge r b)"], 3000);
  }
}

// Updates that add up may happen together (two workers count themselves done at once); what
// reads the sum waits an ε after both.
TEST(SequentialSearch, SchedulesAdditiveUpdatesTogetherAndReadsAfterThem) {
  const Searched s = search(pddl::parse_domain_text(R"((define (domain tally) (:requirements :typing :durative-actions :fluents)
  (:types worker)
  (:predicates (idle ?w - worker) (closed))
  (:functions (done))
  (:durative-action work :parameters (?w - worker) :duration (= ?duration 5)
    :condition (at start (idle ?w)) :effect (and (at start (not (idle ?w))) (at end (increase (done) 1))))
  (:durative-action close :parameters () :duration (= ?duration 1)
    :condition (at start (>= (done) 2)) :effect (at end (closed)))))"),
                            "(define (problem p) (:domain tally) (:objects w1 w2 - worker)"
                            " (:init (idle w1) (idle w2) (= (done) 0)) (:goal (closed)))");
  ASSERT_TRUE(s.actions);
  EXPECT_EQ(validate(s), "");
  const solve::TimedPlan plan = solve::earliest_schedule(s.task, *s.actions, 1);
  EXPECT_EQ(plan.makespan, 6001);  // both work 0..5, close starts at 5.001
}

// Random numeric tasks: tanks filled for as long as their level is short of a random cap (a
// duration read from the state), drained by jobs that need a level and may share a counter they
// increase; goals are jobs done. Every plan the search finds is validated as printed, and most
// tasks (all are solvable: each job's tank can be refilled) get one.
TEST(SequentialSearch, PlansOfRandomNumericTasksAreValid) {
  std::mt19937 rng(11);
  int planned = 0;
  constexpr int kTasks = 60;
  for (int t = 0; t < kTasks; ++t) {
    const int tanks = 1 + static_cast<int>(rng() % 3);
    const int jobs = 1 + static_cast<int>(rng() % 4);
    std::string domain = "(define (domain tanks) (:requirements :durative-actions :numeric-fluents)"
                         " (:predicates (ready)";
    for (int j = 0; j < jobs; ++j) domain += " (done" + std::to_string(j) + ")";
    domain += ") (:functions (count)";
    for (int k = 0; k < tanks; ++k) domain += " (level" + std::to_string(k) + ")";
    domain += ")";
    std::string init = "(ready) (= (count) 0)";
    for (int k = 0; k < tanks; ++k) {
      const std::string level = "(level" + std::to_string(k) + ")";
      const int cap = 6 + static_cast<int>(rng() % 10);
      domain += " (:durative-action fill" + std::to_string(k) + " :parameters () :duration (= ?duration (/ (- " +
                std::to_string(cap) + " " + level + ") 3)) :condition (at start (< " + level + " " + std::to_string(cap) +
                ")) :effect (at end (assign " + level + " " + std::to_string(cap) + ")))";
      init += " (= " + level + " " + std::to_string(rng() % 6) + ")";
    }
    std::string goal;
    for (int j = 0; j < jobs; ++j) {
      const std::string level = "(level" + std::to_string(rng() % tanks) + ")";
      const int need = 1 + static_cast<int>(rng() % 6);
      const bool counts = rng() % 2 == 0;
      domain += " (:durative-action job" + std::to_string(j) + " :parameters () :duration (= ?duration " +
                std::to_string(1 + rng() % 4) + ") :condition (and (at start (ready)) (at start (>= " + level + " " +
                std::to_string(need) + "))) :effect (and (at start (decrease " + level + " " + std::to_string(need) +
                ")) (at end (done" + std::to_string(j) + "))" + (counts ? " (at end (increase (count) 1))" : "") + "))";
      goal += " (done" + std::to_string(j) + ")";
    }
    domain += ")";
    const std::string problem = "(define (problem p) (:domain tanks) (:init " + init + ") (:goal (and" + goal + ")))";
    const Searched s = search(pddl::parse_domain_text(domain), problem);
    if (!s.actions) continue;
    ++planned;
    EXPECT_EQ(validate(s), "") << domain << "\n" << problem;
  }
  EXPECT_GE(planned, kTasks * 9 / 10);
}

// The six-point example and a route through two passing loops: valid plans, validated as printed.
class SequentialSearchOnRailway : public ::testing::TestWithParam<const char*> {};

TEST_P(SequentialSearchOnRailway, FindsAValidPlan) {
  const std::string root = source_dir();
  const Searched s = search(pddl::parse_domain_file(root + "/domains/railway/domain.pddl"), "", root + GetParam());
  ASSERT_TRUE(s.actions);
  EXPECT_EQ(validate(s), "");
}

INSTANTIATE_TEST_SUITE_P(Instances, SequentialSearchOnRailway,
                         ::testing::Values("/problems/railway/example.pddl", "/tests/fixtures/solve/route-2-2.pddl"));

}  // namespace
}  // namespace dartplan::testing
