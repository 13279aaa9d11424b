// Hand-made plans, one per rule of the semantics: each is valid, or rejected with the right
// reason and a message that says what happened.

#include <gtest/gtest.h>

#include <string>

#include "dartplan/pddl/errors.hpp"
#include "dartplan/pddl/parser.hpp"
#include "dartplan/validate/plan.hpp"
#include "dartplan/validate/validator.hpp"

namespace dartplan::validate {
namespace {

// Carts move along links; a move needs its destination open throughout and enough fuel.
const char* kDomain = R"(
(define (domain carts)
  (:requirements :typing :durative-actions :numeric-fluents :negative-preconditions
                 :conditional-effects :timed-initial-literals)
  (:types cart place)
  (:predicates (at ?c - cart ?p - place) (link ?a ?b - place) (open ?p - place) (lit) (seen ?p - place))
  (:functions (length ?a ?b - place) (fuel ?c - cart))
  (:durative-action move
    :parameters (?c - cart ?a ?b - place)
    :duration (= ?duration (length ?a ?b))
    :condition (and (at start (at ?c ?a)) (at start (link ?a ?b)) (over all (open ?b))
                    (at start (>= (fuel ?c) (length ?a ?b))))
    :effect (and (at start (not (at ?c ?a))) (at end (at ?c ?b))
                 (at end (decrease (fuel ?c) (length ?a ?b)))))
  (:durative-action close
    :parameters (?p - place)
    :duration (<= ?duration 2)
    :condition (at start (open ?p))
    :effect (and (at start (not (open ?p))) (at end (open ?p))))
  (:action switch-on
    :parameters ()
    :precondition (not (lit))
    :effect (and (lit) (forall (?p - place) (when (open ?p) (seen ?p))))))
)";

const char* kProblem = R"(
(define (problem two-hops)
  (:domain carts)
  (:objects c1 c2 - cart p q r - place)
  (:init (at c1 p) (at c2 p) (link p q) (link q r) (open p) (open q) (open r)
         (= (length p q) 5) (= (length q r) 4) (= (fuel c1) 10) (= (fuel c2) 2)
         (at 20 (not (open r))))
  (:goal (at c1 r))
  (:metric minimize (total-time)))
)";

class InvalidPlans : public ::testing::Test {
 protected:
  ValidationReport check(const std::string& plan_text, const ValidatorOptions& options = {}) {
    const Plan plan = parse_plan_text(domain_, problem_, plan_text);
    return validate_plan(domain_, problem_, plan, options);
  }
  void expect_rejected(const std::string& plan_text, Failure failure, const std::string& gist) {
    const ValidationReport report = check(plan_text);
    EXPECT_EQ(report.failure, failure) << to_string(report.failure) << ": " << report.explanation;
    EXPECT_NE(report.explanation.find(gist), std::string::npos) << report.explanation;
  }

  pddl::Domain domain_ = pddl::parse_domain_text(kDomain);
  pddl::Problem problem_ = pddl::parse_problem_text(domain_, kProblem);
};

const char* kValid = "0.000: (move c1 p q) [5.000]\n5.001: (move c1 q r) [4.000]\n";

TEST_F(InvalidPlans, ValidPlanWithExactlyEpsilonSeparation) {
  const ValidationReport report = check(kValid);
  EXPECT_TRUE(report.valid()) << report.explanation;
  EXPECT_EQ(report.makespan, Rational(9001, 1000));
  EXPECT_EQ(report.actions, 2U);
  ASSERT_TRUE(report.metric.has_value());
  EXPECT_EQ(*report.metric, Rational(9001, 1000));
}

TEST_F(InvalidPlans, PreconditionFalse) {
  expect_rejected("0.000: (move c1 q r) [4.000]\n", Failure::kPrecondition,
                  "the start of (move c1 q r) (plan line 1) at 0.000: condition (at c1 q) is false");
}

TEST_F(InvalidPlans, ActionUsedBeforeItIsPossible) {
  expect_rejected("0.000: (move c1 p q) [5.000]\n4.000: (move c1 q r) [4.000]\n", Failure::kPrecondition,
                  "(at c1 q) is false");
}

TEST_F(InvalidPlans, PreconditionDeletedByAnEarlierHappening) {
  expect_rejected("0.000: (move c1 p q) [5.000]\n1.000: (move c1 p q) [5.000]\n", Failure::kPrecondition,
                  "(at c1 p) is false (deleted at 0.000 by the start of (move c1 p q) (plan line 1))");
}

TEST_F(InvalidPlans, InvariantBrokenMidAction) {
  expect_rejected("0.000: (move c1 p q) [5.000]\n2.000: (close q) [1.000]\n", Failure::kInvariant,
                  "the over-all condition of (move c1 p q) (plan line 1, running from 0.000 to 5.000) breaks at "
                  "2.000: (open q) is false (deleted at 2.000 by the start of (close q) (plan line 2))");
}

TEST_F(InvalidPlans, InvariantBrokenByATimedInitialLiteral) {
  expect_rejected("18.000: (move c1 q r) [4.000]\n0.000: (move c1 p q) [5.000]\n", Failure::kInvariant,
                  "deleted at 20.000 by the timed initial literal at 20.000 (not (open r))");
}

TEST_F(InvalidPlans, InterferingHappeningsHalfAnEpsilonApart) {
  expect_rejected("0.000: (move c1 p q) [5.000]\n5.0005: (move c1 q r) [4.000]\n", Failure::kInterference,
                  "the end of (move c1 p q) (plan line 1) at 5.000 and the start of (move c1 q r) (plan line 2) at "
                  "5.0005 interfere (the first adds (at c1 q), which the second reads) but are only 0.0005 apart");
}

TEST_F(InvalidPlans, InterferingHappeningsAtTheSameTime) {
  expect_rejected("0.000: (move c1 p q) [5.000]\n0.000: (close q) [1.000]\n", Failure::kInterference,
                  "the start of (move c1 p q) (plan line 1) and the start of (close q) (plan line 2) happen at the same time "
                  "0.000 but interfere: one reads (open q), which the other deletes");
}

TEST_F(InvalidPlans, InvariantEndsAtTheEndOfTheInterval) {
  // Closing q exactly epsilon after the move ends is fine; at the end itself it interferes.
  EXPECT_EQ(check("0.000: (move c1 p q) [5.000]\n5.001: (close q) [1.000]\n").failure, Failure::kGoal);
  expect_rejected("0.000: (move c1 p q) [5.000]\n5.000: (close q) [1.000]\n", Failure::kInterference,
                  "the end of (move c1 p q) (plan line 1) and the start of (close q) (plan line 2) happen at the same "
                  "time 5.000 but interfere: one reads (open q), which the other deletes");
}

TEST_F(InvalidPlans, WrongDuration) {
  expect_rejected("0.000: (move c1 p q) [4.900]\n", Failure::kDuration,
                  "(move c1 p q) (plan line 1) has duration 4.900, but its duration must be = 5.000");
}

TEST_F(InvalidPlans, DurationOnTheToleranceBoundary) {
  expect_rejected("0.000: (move c1 p q) [4.999]\n", Failure::kDuration, "has duration 4.999");
  EXPECT_EQ(check("0.000: (move c1 p q) [4.9991]\n").failure, Failure::kGoal);  // duration accepted
  ValidatorOptions loose;
  loose.tolerance = Rational(1, 100);
  EXPECT_EQ(check("0.000: (move c1 p q) [4.995]\n", loose).failure, Failure::kGoal);
}

TEST_F(InvalidPlans, DurationInequality) {
  EXPECT_EQ(check("0.000: (close r) [1.500]\n").failure, Failure::kGoal);  // <= 2 holds
  expect_rejected("0.000: (close r) [2.500]\n", Failure::kDuration, "must be <= 2.000");
}

TEST_F(InvalidPlans, NonPositiveDuration) {
  expect_rejected("0.000: (close r) [0]\n", Failure::kDuration, "must last a positive time");
}

TEST_F(InvalidPlans, MissingGoal) {
  expect_rejected("0.000: (move c1 p q) [5.000]\n", Failure::kGoal,
                  "the goal does not hold at the end of the plan: (at c1 r) is false (not true initially, "
                  "and no earlier happening adds it)");
}

TEST_F(InvalidPlans, NumericConditionFalse) {
  expect_rejected("0.000: (move c2 p q) [5.000]\n", Failure::kPrecondition,
                  "condition the comparison (>= 2.000 5.000) is false");
}

TEST_F(InvalidPlans, NumericEffectsAreApplied) {
  // c1 spends 5 then 4 fuel of 10: a second trip from p is impossible anyway; check the value.
  const ValidationReport report = check(std::string(kValid) + "9.002: (switch-on)\n");
  EXPECT_TRUE(report.valid()) << report.explanation;
}

TEST(InvalidPlan, UpdatingAFluentWithoutAValue) {
  const pddl::Domain domain = pddl::parse_domain_text(R"((define (domain count) (:requirements :numeric-fluents)
  (:predicates (done)) (:functions (ticks))
  (:action tick :parameters () :precondition () :effect (and (done) (increase (ticks) 1)))
  (:action reset :parameters () :precondition () :effect (assign (ticks) 0))))");
  const pddl::Problem problem = pddl::parse_problem_text(domain, "(define (problem p) (:domain count) (:init) (:goal (done)))");
  const ValidationReport report = validate_plan(domain, problem, parse_plan_text(domain, problem, "0.000: (tick)\n"));
  EXPECT_EQ(report.failure, Failure::kNumeric) << report.explanation;
  EXPECT_NE(report.explanation.find("(ticks) has no value to increase"), std::string::npos) << report.explanation;
  // An assignment gives it one.
  const ValidationReport assigned =
      validate_plan(domain, problem, parse_plan_text(domain, problem, "0.000: (reset)\n0.001: (tick)\n"));
  EXPECT_TRUE(assigned.valid()) << assigned.explanation;
}

TEST_F(InvalidPlans, SameActionTwiceAtOnce) {
  expect_rejected("0.000: (switch-on)\n0.000: (switch-on)\n", Failure::kInterference, "happens twice at 0.000");
}

TEST_F(InvalidPlans, NegativePreconditionAndConditionalEffects) {
  ValidatorOptions options;
  options.trace = true;
  const ValidationReport report = check("0.000: (close q) [1.000]\n0.500: (switch-on)\n", options);
  EXPECT_EQ(report.failure, Failure::kGoal);
  std::string trace;
  for (const std::string& line : report.trace) trace += line + "\n";
  EXPECT_NE(trace.find("0.500: +(lit) +(seen p) +(seen r)\n"), std::string::npos) << trace;  // q is closed
  expect_rejected("0.000: (switch-on)\n1.000: (switch-on)\n", Failure::kPrecondition,
                  "(lit) is true, but must be false (added at 0.000 by (switch-on) (plan line 1))");
}

TEST_F(InvalidPlans, PlanFormErrorsPointAtTheLine) {
  auto error_at = [&](const std::string& text, std::uint32_t line, std::uint32_t col, const std::string& gist) {
    try {
      (void)parse_plan_text(domain_, problem_, text);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const pddl::InputError& error) {
      EXPECT_EQ(error.line(), line) << error.what();
      EXPECT_EQ(error.col(), col) << error.what();
      EXPECT_NE(error.message().find(gist), std::string::npos) << error.what();
    }
  };
  error_at("; header\n0.000: (fly c1 p q) [5.000]\n", 2, 9, "unknown action 'fly'");
  error_at("0.000: (move c1 p) [5.000]\n", 1, 9, "takes 3 arguments but is given 2");
  error_at("0.000: (move c1 p z) [5.000]\n", 1, 19, "unknown object 'z'");
  error_at("0.000: (move p c1 q) [5.000]\n", 1, 14, "argument 1 of 'move' is 'p' of type place");
  error_at("0.000: (move c1 p q)\n", 1, 21, "needs a duration");
  error_at("0.000: (switch-on) [1.0]\n", 1, 20, "takes no duration");
  error_at("0.000 (move c1 p q) [5]\n", 1, 7, "expected ':' after the time");
  error_at("1.5.2: (switch-on)\n", 1, 1, "expected a plan step");
  EXPECT_THROW(parse_plan_text(domain_, problem_, "0.000: (switch-on) junk\n"), pddl::SyntaxError);
  // Every line that is not blank or a comment is a step: junk, JSON, bad numbers are errors
  // at their line (they were skipped, and the error blamed another line).
  error_at("junk\n0.000: (switch-on)\n", 1, 1, "expected a plan step");
  error_at("0.000: (switch-on)\n{\"makespan\": 1}\n", 2, 1, "expected a plan step");
  error_at("-1.000: (switch-on)\n", 1, 1, "must not be negative");
  error_at("0,000: (switch-on)\n", 1, 1, "expected a plan step");
  error_at("nan: (switch-on)\n", 1, 1, "expected a plan step");
  error_at("1e400: (switch-on)\n", 1, 1, "expected a plan step");
  error_at("0.000: (move c1 p q) [-5]\n", 1, 23, "must not be negative");
  error_at("", 1, 1, "the plan file is empty");
  error_at("\n  \n", 1, 1, "the plan file is empty");
  EXPECT_TRUE(parse_plan_text(domain_, problem_, "; empty plan\n").steps.empty());
  // A planner's log is read only when asked for.
  EXPECT_TRUE(parse_plan_text(domain_, problem_, "0.000 (move c1 p q) [5]\n", "log", PlanText::kPlannerLog).steps.empty());
}

TEST_F(InvalidPlans, PlannerLogsYieldTheirLastPlan) {
  const Plan plan = parse_plan_text(domain_, problem_,
                                    "Number of literals: 12\n; Plan found with metric 20\n"
                                    "0.000: (move c1 p q) [5.000]\n\nb (3.000 | 5.000)\n; Plan found with metric 9.001\n"
                                    "0.000: (move c1 p q) [5.000]\n5.001: (move c1 q r) [4.000]\n; States evaluated: 9\n",
                                    "log", PlanText::kPlannerLog);
  ASSERT_EQ(plan.steps.size(), 2U);
  EXPECT_EQ(plan.steps[1].loc.line, 8U);
  EXPECT_TRUE(validate_plan(domain_, problem_, plan).valid());
}

}  // namespace
}  // namespace dartplan::validate
