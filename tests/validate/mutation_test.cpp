// Mutation tests: valid published plans, perturbed in ways that break a rule, must be rejected
// for that reason.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "dartplan/pddl/parser.hpp"
#include "dartplan/validate/plan.hpp"
#include "dartplan/validate/validator.hpp"
#include "support/pddl_fixtures.hpp"

namespace dartplan::validate {
namespace {

namespace fs = std::filesystem;

class Mutations : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    if (testing::shared_dir().empty()) GTEST_SKIP() << "../shared is absent";
    const fs::path railway = fs::path(testing::shared_dir()) / "benchmarks/railway";
    const std::string instance = GetParam();
    const int number = std::stoi(instance.substr(1));
    domain_ = pddl::parse_domain_file((railway / "domain.pddl").string());
    problem_ = pddl::parse_problem_file(
        domain_, (railway / (number <= 100 ? "nominal" : "disrupted") / (instance + ".pddl")).string());
    plan_ = parse_plan_file(domain_, problem_, (railway / "reference-plans/popf" / (instance + ".plan")).string());
    ASSERT_TRUE(validate_plan(domain_, problem_, plan_).valid());
  }

  const std::string& action_of(const PlanStep& step) const { return domain_.actions[step.action].name; }
  ValidationReport check(const Plan& plan) const { return validate_plan(domain_, problem_, plan); }

  pddl::Domain domain_;
  pddl::Problem problem_;
  Plan plan_;
};

TEST_P(Mutations, ShortenedDurationIsRejectedForItsDuration) {
  ASSERT_FALSE(plan_.steps.empty());
  for (std::size_t i = 0; i < plan_.steps.size(); ++i) {
    Plan mutant = plan_;
    mutant.steps[i].duration = *mutant.steps[i].duration - Rational(1, 100);
    const ValidationReport report = check(mutant);
    EXPECT_EQ(report.failure, Failure::kDuration) << "step " << i << ": " << report.explanation;
  }
}

TEST_P(Mutations, BoardingBeforeArrivalIsRejected) {
  std::size_t mutated = 0;
  for (std::size_t i = 0; i < plan_.steps.size(); ++i) {
    if (action_of(plan_.steps[i]) != "board-passengers" || plan_.steps[i].time < Rational(1)) continue;
    Plan mutant = plan_;
    mutant.steps[i].time = mutant.steps[i].time - Rational(1, 2);
    const ValidationReport report = check(mutant);
    EXPECT_EQ(report.failure, Failure::kPrecondition) << "step " << i << ": " << report.explanation;
    EXPECT_NE(report.explanation.find("(train-at "), std::string::npos) << report.explanation;
    ++mutated;
  }
  EXPECT_GT(mutated, 0U);
}

TEST_P(Mutations, BoardingWithinEpsilonOfArrivalInterferes) {
  std::size_t mutated = 0;
  for (std::size_t i = 0; i < plan_.steps.size(); ++i) {
    if (action_of(plan_.steps[i]) != "board-passengers" || plan_.steps[i].time < Rational(1)) continue;
    Plan mutant = plan_;
    mutant.steps[i].time = mutant.steps[i].time - Rational(1, 2000);  // 0.0005 after the arrival
    const ValidationReport report = check(mutant);
    EXPECT_EQ(report.failure, Failure::kInterference) << "step " << i << ": " << report.explanation;
    ++mutated;
  }
  EXPECT_GT(mutated, 0U);
}

TEST_P(Mutations, DroppedStepIsRejected) {
  ASSERT_FALSE(plan_.steps.empty());
  for (std::size_t i = 0; i < plan_.steps.size(); ++i) {
    Plan mutant = plan_;
    mutant.steps.erase(mutant.steps.begin() + static_cast<std::ptrdiff_t>(i));
    const ValidationReport report = check(mutant);
    EXPECT_TRUE(report.failure == Failure::kGoal || report.failure == Failure::kPrecondition)
        << "step " << i << ": " << to_string(report.failure) << " " << report.explanation;
  }
}

TEST_P(Mutations, SwappedEndpointsAreRejected) {
  std::size_t mutated = 0;
  for (std::size_t i = 0; i < plan_.steps.size(); ++i) {
    if (action_of(plan_.steps[i]) != "drive-train") continue;
    Plan mutant = plan_;
    std::swap(mutant.steps[i].args[1], mutant.steps[i].args[2]);  // ?from and ?to
    const ValidationReport report = check(mutant);
    EXPECT_EQ(report.failure, Failure::kPrecondition) << "step " << i << ": " << report.explanation;
    ++mutated;
  }
  EXPECT_GT(mutated, 0U);
}

// Small and large, nominal and disrupted.
INSTANTIATE_TEST_SUITE_P(Published, Mutations, ::testing::Values("p1", "p7", "p55", "p101", "p150"));

}  // namespace
}  // namespace dartplan::validate
