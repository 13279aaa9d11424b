// The paper's railway metrics on hand-computed plans: a slowdown, a blockage, an engine failure,
// and the six-point example. Every plan is validated first, so the fixtures are real plans.

#include <gtest/gtest.h>

#include <string>

#include "dartplan/railway/analysis.hpp"
#include "dartplan/railway/explanation.hpp"
#include "dartplan/validate/plan.hpp"
#include "dartplan/validate/validator.hpp"
#include "support/pddl_fixtures.hpp"

namespace dartplan::testing {
namespace {

// a - b (10 km) - c, broad; t1 (1.0 km/min) at a boards at b; e1 waits at a.
std::string line_problem(const std::string& extra) {
  return R"((define (problem line) (:domain railway)
  (:objects a b c - track-point t1 - train e1 - engine s1 - station broad meter - gauge-type)
  (:init
    (connected a b) (connected b a) (connected b c) (connected c b)
    (track-accessible a b) (track-accessible b a) (track-accessible b c) (track-accessible c b)
    (track-clear a b) (track-clear b a) (track-clear b c) (track-clear c b)
    (track-gauge a b broad) (track-gauge b a broad) (track-gauge b c broad) (track-gauge c b broad)
    (upward a b) (downward b a) (upward b c) (downward c b)
    (= (distance a b) 10) (= (distance b a) 10) (= (distance b c) 10) (= (distance c b) 10)
    (= (slowdown b c) 0) (= (slowdown c b) 0) (= (slowdown b a) 0)
    (free c) (train-gauge t1 broad) (= (train-speed t1) 1.0) (train-going-up t1)
    (engine-gauge e1 broad) (= (engine-speed e1) 1.0) (= (engine-attach-time e1) 5) (engine-going-down e1)
    (platform-at b s1) (boarding-point t1 b) (= (boarding-time t1 s1) 1) (= (turnout-time) 1)
)" + extra + R"()
  (:goal (passengers-boarded t1 b)))
)";
}

struct Analyzed {
  railway::PlanAnalysis metrics;
  bool valid = false;
  std::string why;
};

Analyzed analyze(const std::string& problem_text, const std::string& plan_text) {
  const pddl::Domain domain = pddl::parse_domain_file(source_dir() + "/domains/railway/domain.pddl");
  const pddl::Problem problem = pddl::parse_problem_text(domain, problem_text);
  const validate::Plan plan = validate::parse_plan_text(domain, problem, plan_text);
  const validate::ValidationReport report = validate::validate_plan(domain, problem, plan);
  return {railway::analyze_plan(domain, problem, plan), report.valid(), report.explanation};
}

TEST(Analysis, ASlowdownAddsItsExtraTravelTime) {
  // Half speed on a - b: 20 min instead of 10.
  const Analyzed a = analyze(line_problem("(train-at t1 a) (free b) (= (slowdown a b) 0.5) (engine-at e1 c)"
                                          " (engine-free e1) (train-not-blocked t1 a) (engine-not-damaged t1 a)"),
                             "0.000: (drive-train t1 a b broad) [20.000]\n20.001: (board-passengers t1 s1 b) [1.000]\n");
  ASSERT_TRUE(a.valid) << a.why;
  EXPECT_EQ(a.metrics.slowdown_delay, Rational(10));
  EXPECT_EQ(a.metrics.total_delay, Rational(10));  // arrives at 20, ideally at 10
  EXPECT_EQ(a.metrics.blockage_delay, Rational(0));
  EXPECT_EQ(a.metrics.makespan, Rational(21001, 1000));
  EXPECT_EQ(a.metrics.plan_length, 2U);
}

TEST(Analysis, ABlockageCountsItsResolutionAndDelaysTheArrival) {
  const Analyzed a = analyze(line_problem("(train-at t1 a) (free b) (= (slowdown a b) 0) (engine-at e1 c) (engine-free e1)"
                                          " (train-blocked t1 a) (= (train-blockage-time t1 a) 3) (engine-not-damaged t1 a)"),
                             "0.000: (resolve-train-blockage t1 a) [3.000]\n3.001: (drive-train t1 a b broad) [10.000]\n"
                             "13.002: (board-passengers t1 s1 b) [1.000]\n");
  ASSERT_TRUE(a.valid) << a.why;
  EXPECT_EQ(a.metrics.blockage_delay, Rational(3));
  EXPECT_EQ(a.metrics.total_delay, Rational(3001, 1000));  // arrives at 13.001, ideally at 10
  EXPECT_EQ(a.metrics.slowdown_delay, Rational(0));
}

TEST(Analysis, AnEngineFailureCountsTheDispatchAndTheAttach) {
  // t1's engine failed at b (heading up); e1 waits down-line at a, heading down: it drives onto
  // b, attaches, and hauls t1 to c and back to its boarding point b.
  const Analyzed a = analyze(
      line_problem("(train-at t1 b) (engine-at e1 a) (engine-free e1) (free c) (= (slowdown a b) 0)"
                   " (engine-damaged t1 b) (train-not-blocked t1 b) (engine-not-damaged t1 c) (train-not-blocked t1 c)"),
      "0.000: (drive-engine-to-damaged-up-train e1 t1 a b broad) [10.000]\n10.001: (attach-engine e1 t1 b) [5.000]\n"
      "15.002: (drive-assisted-train e1 t1 b c broad) [10.000]\n25.003: (drive-assisted-train e1 t1 c b broad) [10.000]\n"
      "35.004: (board-passengers t1 s1 b) [1.000]\n");
  ASSERT_TRUE(a.valid) << a.why;
  EXPECT_EQ(a.metrics.engine_failure_delay, Rational(15));  // 10 to reach it, 5 to attach
  // Hauled to c (ideally at 10, actually 25.002) and back to b (ideally 20, actually 35.003).
  EXPECT_EQ(a.metrics.total_delay, Rational(15002 + 15003, 1000));
  ASSERT_EQ(a.metrics.trains.size(), 1U);
  EXPECT_EQ(a.metrics.trains[0].arrivals, 2U);
}

TEST(Analysis, TheSixPointExampleDelaysTheTrainThatWaitsForTheCrossing) {
  const pddl::Domain domain = pddl::parse_domain_file(source_dir() + "/domains/railway/domain.pddl");
  const pddl::Problem problem = pddl::parse_problem_file(domain, source_dir() + "/problems/railway/example.pddl");
  // Table 1 of the paper with ε-separations (the plan the CLI tests validate).
  const validate::Plan plan =
      validate::parse_plan_file(domain, problem, source_dir() + "/tests/fixtures/railway/example-table1.plan");
  const validate::ValidationReport report = validate::validate_plan(domain, problem, plan);
  ASSERT_TRUE(report.valid()) << report.explanation;
  const railway::PlanAnalysis a = railway::analyze_plan(domain, problem, plan);
  EXPECT_EQ(a.plan_length, 13U);
  EXPECT_EQ(a.actions.at("turnout"), 3U);
  ASSERT_EQ(a.trains.size(), 2U);
  // t1 (1.0 km/min): ε late at D, 2ε at E (after boarding 2 min), ... 0 + 0.001 + 0.003 + 0.004.
  EXPECT_EQ(a.trains[0].delay, Rational(8, 1000));
  // t2 (1.1 km/min): arrivals at E, C, B, A at 37.365, 51.002, 80.094, 134.640 against the ideal
  // 400/11, 50, 53 + 100/11 and 53 + 700/11 (3 min boarding at C): mostly the wait at C for t1.
  EXPECT_EQ(a.trains[1].delay, Rational(303101, 1000) - Rational(2916, 11));
  EXPECT_EQ(a.total_delay, a.trains[0].delay + a.trains[1].delay);
}

// The missing facts of an unsolvable answer, grouped into sentences a dispatcher reads.
TEST(Explanation, MissingFactsReadAsWhatIsWrongWithTheLine) {
  EXPECT_EQ(railway::describe_missing_facts({{"train-not-blocked", {"t1", "p60"}},
                                             {"engine-not-damaged", {"t1", "p60"}},
                                             {"track-gauge", {"p57", "p60", "broad"}},
                                             {"track-gauge", {"p60", "p59", "broad"}},
                                             {"track-clear", {"m3", "m4"}},
                                             {"free", {"p9"}}}),
            "t1 is blocked at p60; t1's engine is damaged at p60; the tracks p57–p60 and p60–p59 are not broad gauge; "
            "the track m3–m4 is blocked; (free p9) does not hold");
}

}  // namespace
}  // namespace dartplan::testing
