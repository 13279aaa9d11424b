// The DART domain (domains/railway/domain.pddl) against its corrected variant
// (domain-fixed.pddl): each fixture shows one quirk of the published model changing what can be
// planned, and where the quirks do not matter both domains give the same makespans.

#include <gtest/gtest.h>

#include <string>

#include "dartplan/ground/grounder.hpp"
#include "dartplan/ground/simplifier.hpp"
#include "dartplan/solve/plan_validation.hpp"
#include "dartplan/solve/planner.hpp"
#include "dartplan/validate/plan.hpp"
#include "dartplan/validate/validator.hpp"
#include "support/pddl_fixtures.hpp"
#include "support/solving.hpp"

namespace dartplan::testing {
namespace {

std::string domain_path(const std::string& name) { return source_dir() + "/domains/railway/" + name + ".pddl"; }
std::string fixture_path(const std::string& name) { return source_dir() + "/tests/fixtures/railway/" + name + ".pddl"; }

std::unique_ptr<Solved> solve_file(const std::string& domain, const std::string& problem_path) {
  solve::SolveOptions options;
  options.time_limit_seconds = 60;
  return solve_problem(pddl::parse_domain_file(domain_path(domain)), "", problem_path, options);
}

TEST(RailwayDomain, OnlyTheFixedDomainLetsATrainDepartFromAPointWithoutItsFacts) {
  const auto faithful = solve_file("domain", fixture_path("departs-midway"));
  EXPECT_EQ(faithful->result.outcome, solve::Outcome::kUnsolvable) << faithful->text;
  const auto fixed = solve_file("domain-fixed", fixture_path("departs-midway"));
  ASSERT_EQ(fixed->result.outcome, solve::Outcome::kPlan) << fixed->result.reason;
  EXPECT_EQ(units_text(fixed->result.plan.makespan), "21.002") << fixed->text;  // 10 + ε + 10 + ε + 1
  EXPECT_EQ(fixed->result.status, solve::MakespanStatus::kOptimal);
}

TEST(RailwayDomain, OnlyTheFaithfulDomainLetsAnEngineFreeThePointUnderADamagedTrain) {
  const auto faithful = solve_file("domain", fixture_path("engine-leaves-train"));
  ASSERT_EQ(faithful->result.outcome, solve::Outcome::kPlan) << faithful->result.reason;
  EXPECT_EQ(units_text(faithful->result.plan.makespan), "21.003") << faithful->text;
  EXPECT_EQ(faithful->text.find("attach-engine"), std::string::npos) << faithful->text;

  // The same plan under the corrected domain: the engine may not leave while t1 stands at p.
  const pddl::Domain fixed_domain = pddl::parse_domain_file(domain_path("domain-fixed"));
  const pddl::Problem fixed_problem = pddl::parse_problem_file(fixed_domain, fixture_path("engine-leaves-train"));
  const validate::ValidationReport report =
      validate::validate_plan(fixed_domain, fixed_problem, validate::parse_plan_text(fixed_domain, fixed_problem, faithful->text));
  EXPECT_EQ(report.failure, validate::Failure::kPrecondition) << report.explanation;

  // There t1 must be hauled out of the way first: attach (5 min) and drive to q.
  const auto fixed = solve_file("domain-fixed", fixture_path("engine-leaves-train"));
  ASSERT_EQ(fixed->result.outcome, solve::Outcome::kPlan) << fixed->result.reason;
  EXPECT_NE(fixed->text.find("(attach-engine e1 t1 p)"), std::string::npos) << fixed->text;
  EXPECT_EQ(units_text(fixed->result.plan.makespan), "26.004") << fixed->text;
}

TEST(RailwayDomain, BothDomainsAgreeWhereTheQuirksDoNotMatter) {
  const std::string example = source_dir() + "/problems/railway/example.pddl";
  EXPECT_EQ(solve_file("domain", example)->result.plan.makespan, solve_file("domain-fixed", example)->result.plan.makespan);
  const std::string shared = shared_dir();
  if (shared.empty()) GTEST_SKIP() << "../shared is absent";
  for (const char* instance : {"nominal/p1", "disrupted/p101", "disrupted/p131"}) {
    const std::string path = shared + "/benchmarks/railway/" + instance + ".pddl";
    const auto faithful = solve_file("domain", path);
    const auto fixed = solve_file("domain-fixed", path);
    ASSERT_EQ(fixed->result.outcome, solve::Outcome::kPlan) << instance << ": " << fixed->result.reason;
    EXPECT_EQ(faithful->result.plan.makespan, fixed->result.plan.makespan) << instance;
    EXPECT_EQ(fixed->result.status, solve::MakespanStatus::kOptimal) << instance;
  }
}

}  // namespace
}  // namespace dartplan::testing
