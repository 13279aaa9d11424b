// Timed initial literals as PDDL 2.1 has them and the validator applies them: a happening at a
// fixed time that interferes, like any other, within ε; that happens even after the plan's last
// action, so a goal it deletes must be reached again after it. Every encoding that declares
// them and the interleaving search must reach the same optimum; each plan is validated as
// printed.

#include <gtest/gtest.h>

#include <string>

#include "dartplan/core/time_units.hpp"
#include "dartplan/encodings/registry.hpp"
#include "dartplan/solve/sequential_search.hpp"
#include "support/solving.hpp"

namespace dartplan::testing {
namespace {

struct TimedFixture {
  const char* name;
  const char* domain;
  const char* problem;
  const char* makespan;
};

// `ship` needs the window open over all of it: it starts an ε after the window opens.
const char* const kWindowDomain = R"((define (domain window) (:requirements :durative-actions :timed-initial-literals)
  (:predicates (open) (shipped))
  (:durative-action ship :parameters () :duration (= ?duration 3) :condition (over all (open)) :effect (at end (shipped)))))";

// `paint` makes the goal; a literal at 5 takes it away again, so a paint must end after 5.
const char* const kFadeDomain = R"((define (domain fade) (:requirements :durative-actions :timed-initial-literals)
  (:predicates (painted))
  (:durative-action paint :parameters () :duration (= ?duration 1) :condition () :effect (at end (painted)))))";

// Two windows for one job of 4: the first (0..3) is too short, so it waits for the second.
const char* const kTwoWindowsProblem =
    "(define (problem p) (:domain window) (:init (open) (at 3 (not (open))) (at 8 (open)) (at 20 (not (open)))) "
    "(:goal (shipped)))";

const std::vector<TimedFixture>& fixtures() {
  static const std::vector<TimedFixture> kFixtures{
      {"WaitsForTheWindow", kWindowDomain,
       "(define (problem p) (:domain window) (:init (at 10 (open)) (at 20 (not (open)))) (:goal (shipped)))", "13.001"},
      {"ReachesTheGoalAgainAfterALiteralTakesItAway", kFadeDomain,
       "(define (problem p) (:domain fade) (:init (painted) (at 5 (not (painted)))) (:goal (painted)))", "5.001"},
      {"SkipsAWindowTooShort",
       R"((define (domain window) (:requirements :durative-actions :timed-initial-literals)
  (:predicates (open) (shipped))
  (:durative-action ship :parameters () :duration (= ?duration 4) :condition (over all (open)) :effect (at end (shipped)))))",
       kTwoWindowsProblem, "12.001"},
      // The goal is read after the last literal, not at the last action: (late) comes at 20.
      {"ReadsTheGoalAfterTheLastLiteral",
       R"((define (domain window) (:requirements :durative-actions :timed-initial-literals)
  (:predicates (open) (shipped) (late))
  (:durative-action ship :parameters () :duration (= ?duration 3) :condition (over all (open)) :effect (at end (shipped)))))",
       "(define (problem p) (:domain window) (:init (open) (at 20 (late))) (:goal (and (shipped) (late))))", "3.000"},
      // A literal makes (open) again after a ship took it away: the second ship is supported by
      // the literal at 10, not by the initial state.
      {"TakesALiteralAsTheSupportOfALaterRead",
       R"((define (domain gate) (:requirements :durative-actions :timed-initial-literals)
  (:types job) (:predicates (open) (done ?j - job))
  (:durative-action pass :parameters (?j - job) :duration (= ?duration 2)
    :condition (at start (open)) :effect (and (at start (not (open))) (at end (done ?j))))))",
       "(define (problem p) (:domain gate) (:objects a b - job) (:init (open) (at 10 (open))) "
       "(:goal (and (done a) (done b))))",
       "12.001"},
  };
  return kFixtures;
}

std::vector<std::string> encodings_with_timed_literals() {
  std::vector<std::string> out;
  for (const encodings::EncodingInfo& info : encodings::registered_encodings()) {
    if (info.supports(ground::TaskFeature::kTimedInitialLiterals)) out.push_back(info.name);
  }
  return out;
}

TEST(TimedLiterals, EveryEncodingDeclaresThem) {
  const std::vector<std::string> names = encodings_with_timed_literals();
  EXPECT_NE(std::find(names.begin(), names.end(), "parallel"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "sequential"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "causal"), names.end());
}

class TimedLiteralEncodings : public ::testing::TestWithParam<std::tuple<std::string, TimedFixture>> {};

TEST_P(TimedLiteralEncodings, FindTheOptimumTheLiteralsAllow) {
  const auto& [encoding, fixture] = GetParam();
  solve::SolveOptions options;
  options.encoding = encoding;
  options.time_limit_seconds = 60;
  options.search_first = false;  // the formula alone
  const auto s = solve_problem(pddl::parse_domain_text(fixture.domain), fixture.problem, "", options);
  ASSERT_EQ(s->result.outcome, solve::Outcome::kPlan) << s->result.reason;  // validated as printed
  EXPECT_EQ(units_text(s->result.plan.makespan), fixture.makespan) << s->text;
  EXPECT_NE(s->result.status, solve::MakespanStatus::kBestFound) << s->result.reason;
}

INSTANTIATE_TEST_SUITE_P(TimedLiterals, TimedLiteralEncodings,
                         ::testing::Combine(::testing::ValuesIn(encodings_with_timed_literals()), ::testing::ValuesIn(fixtures())),
                         [](const auto& param) { return std::get<0>(param.param) + "_" + std::get<1>(param.param).name; });

class TimedLiteralSearch : public ::testing::TestWithParam<TimedFixture> {};

// The interleaving search places actions around the literals as around other trains.
TEST_P(TimedLiteralSearch, PlansAroundTheLiterals) {
  const TimedFixture& fixture = GetParam();
  const pddl::Domain domain = pddl::parse_domain_text(fixture.domain);
  const pddl::Problem problem = pddl::parse_problem_text(domain, fixture.problem);
  const ground::GroundTask task = ground::simplify(ground::ground(domain, problem));
  EXPECT_FALSE(solve::find_sequential_plan(task, {60, 100'000, nullptr}));  // an untimed sequence cannot say when
  const std::optional<solve::TimedPlan> plan = solve::find_interleaved_plan(task, 1, {60, 100'000, nullptr});
  ASSERT_TRUE(plan);
  EXPECT_EQ(units_text(plan->makespan), fixture.makespan);
  EXPECT_EQ(solve::validating_checker(domain, problem, task, Rational(1, 1000))(*plan), "") << solve::plan_text(task, *plan);
}

INSTANTIATE_TEST_SUITE_P(TimedLiterals, TimedLiteralSearch, ::testing::ValuesIn(fixtures()),
                         [](const auto& param) { return std::string(param.param.name); });

// A time between two units cannot be met by a plan timed in units: refused by name.
TEST(TimedLiterals, ALiteralFinerThanTheResolutionIsRefusedByName) {
  solve::SolveOptions options;
  options.search_first = false;
  options.time_limit_seconds = 10;
  try {
    (void)solve_problem(pddl::parse_domain_text(kWindowDomain),
                        "(define (problem p) (:domain window) (:init (at 10.0005 (open))) (:goal (shipped)))", "", options);
    ADD_FAILURE() << "a literal at 10.0005 was taken";
  } catch (const encodings::UnsupportedTask& e) {
    EXPECT_NE(std::string(e.what()).find("10.0005"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dartplan::testing
