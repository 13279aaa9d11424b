// The published POPF and OPTIC plans for the railway benchmark (../shared). VAL at tolerance
// 0.001 accepts all 199 POPF plans and rejects 52 OPTIC plans, whose durations are printed
// 0.001 short. Exactly, 73 OPTIC plans have a duration exactly one tolerance off; VAL's verdict
// on them depends on double rounding, which --float-durations reproduces.

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>
#include <string>

#include "dartplan/pddl/parser.hpp"
#include "dartplan/validate/plan.hpp"
#include "dartplan/validate/validator.hpp"
#include "support/pddl_fixtures.hpp"

namespace dartplan::validate {
namespace {

namespace fs = std::filesystem;

struct Verdicts {
  std::size_t plans = 0;
  std::map<std::string, ValidationReport> rejected;  // instance -> report
};

Verdicts validate_all(const std::string& planner, bool float_durations) {
  const fs::path railway = fs::path(testing::shared_dir()) / "benchmarks/railway";
  const pddl::Domain domain = pddl::parse_domain_file((railway / "domain.pddl").string());
  ValidatorOptions options;
  options.float_durations = float_durations;
  Verdicts verdicts;
  for (const auto& entry : fs::directory_iterator(railway / "reference-plans" / planner)) {
    const std::string instance = entry.path().stem().string();
    const int number = std::stoi(instance.substr(1));
    const fs::path problem_file = railway / (number <= 100 ? "nominal" : "disrupted") / (instance + ".pddl");
    const pddl::Problem problem = pddl::parse_problem_file(domain, problem_file.string());
    const Plan plan = parse_plan_file(domain, problem, entry.path().string());
    ValidationReport report = validate_plan(domain, problem, plan, options);
    ++verdicts.plans;
    if (!report.valid()) verdicts.rejected.emplace(instance, std::move(report));
  }
  return verdicts;
}

class PublishedPlans : public ::testing::Test {
 protected:
  void SetUp() override {
    if (testing::shared_dir().empty()) GTEST_SKIP() << "../shared is absent";
  }
};

TEST_F(PublishedPlans, AllPopfPlansAreValid) {
  const Verdicts popf = validate_all("popf", false);
  EXPECT_EQ(popf.plans, 199U);
  for (const auto& [instance, report] : popf.rejected) ADD_FAILURE() << instance << ": " << report.explanation;
}

TEST_F(PublishedPlans, OpticPlansOneToleranceShortAreRejectedForTheirDuration) {
  const Verdicts exact = validate_all("optic", false);
  EXPECT_EQ(exact.plans, 199U);
  EXPECT_EQ(exact.rejected.size(), 73U);
  for (const auto& [instance, report] : exact.rejected) {
    EXPECT_EQ(report.failure, Failure::kDuration) << instance << ": " << report.explanation;
    // e.g. "... has duration 24.999, but its duration must be = 25.000 (tolerance 0.001)"
    const bool one_short = report.explanation.find("has duration 24.999, but its duration must be = 25.000") != std::string::npos ||
                           report.explanation.find("has duration 31.249, but its duration must be = 31.250") != std::string::npos ||
                           report.explanation.find("has duration 19.999, but its duration must be = 20.000") != std::string::npos;
    EXPECT_TRUE(one_short) << instance << ": " << report.explanation;
  }
}

TEST_F(PublishedPlans, InDoublesTheVerdictIsVals) {
  const Verdicts doubles = validate_all("optic", true);
  EXPECT_EQ(doubles.rejected.size(), 52U);
  for (const char* instance : {"p5", "p29", "p100", "p199"}) EXPECT_EQ(doubles.rejected.count(instance), 1U) << instance;
  // Double rounding only ever accepts what exact comparison rejects on the boundary.
  const Verdicts exact = validate_all("optic", false);
  for (const auto& [instance, report] : doubles.rejected) {
    EXPECT_EQ(report.failure, Failure::kDuration) << instance;
    EXPECT_EQ(exact.rejected.count(instance), 1U) << instance;
  }
  const Verdicts popf = validate_all("popf", true);
  EXPECT_TRUE(popf.rejected.empty());
}

}  // namespace
}  // namespace dartplan::validate
