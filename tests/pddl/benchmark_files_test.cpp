// Real files: the published railway benchmark and the IPC temporal domains in ../shared, and the
// project's own railway domain and example. Skipped where ../shared is absent.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "dartplan/pddl/errors.hpp"
#include "dartplan/pddl/parser.hpp"
#include "support/pddl_fixtures.hpp"

namespace dartplan::pddl {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> pddl_files(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".pddl") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// Parses every published instance against `domain`; returns the failures, one line each.
std::vector<std::string> parse_railway_instances(const Domain& domain, const fs::path& railway) {
  std::vector<std::string> failures;
  for (const char* group : {"nominal", "disrupted"}) {
    for (const fs::path& file : pddl_files(railway / group)) {
      try {
        (void)parse_problem_file(domain, file.string());
      } catch (const InputError& error) {
        failures.push_back(error.what());
      }
    }
  }
  return failures;
}

TEST(RailwayBenchmark, All200InstancesParseAgainstThePublishedDomain) {
  const std::string shared = testing::shared_dir();
  if (shared.empty()) GTEST_SKIP() << "../shared is absent";
  const fs::path railway = fs::path(shared) / "benchmarks/railway";
  const Domain domain = parse_domain_file((railway / "domain.pddl").string());
  EXPECT_EQ(pddl_files(railway / "nominal").size() + pddl_files(railway / "disrupted").size(), 200U);
  const auto failures = parse_railway_instances(domain, railway);
  EXPECT_TRUE(failures.empty()) << failures.size() << " failed, first: " << failures.front();
}

TEST(RailwayBenchmark, All200InstancesParseAgainstTheProjectDomain) {
  const std::string shared = testing::shared_dir();
  if (shared.empty()) GTEST_SKIP() << "../shared is absent";
  const Domain domain = parse_domain_file(testing::source_dir() + "/domains/railway/domain.pddl");
  const auto failures = parse_railway_instances(domain, fs::path(shared) / "benchmarks/railway");
  EXPECT_TRUE(failures.empty()) << failures.size() << " failed, first: " << failures.front();
}

TEST(RailwayExample, SixPointNetworkParses) {
  const Domain domain = parse_domain_file(testing::source_dir() + "/domains/railway/domain.pddl");
  const Problem problem =
      parse_problem_file(domain, testing::source_dir() + "/problems/railway/example.pddl");
  EXPECT_EQ(domain.actions.size(), 10U);
  EXPECT_EQ(problem.objects.size(), 11U);  // six points, two trains, one station, two gauges
  EXPECT_EQ(problem.goal.children.size(), 4U);
  ASSERT_TRUE(problem.metric.has_value());
  EXPECT_EQ(problem.metric->expression.kind, NumericExpr::Kind::kTotalTime);
}

// The domain file of an IPC instance: one per domain, or one per instance in some.
fs::path ipc_domain_for(const fs::path& domain_dir, const fs::path& instance) {
  std::string number = instance.stem().string();
  number = number.substr(number.find('-') + 1);
  if (fs::is_directory(domain_dir / "domains")) return domain_dir / "domains" / ("domain-" + number + ".pddl");
  return domain_dir / "domain.pddl";
}

TEST(IpcBenchmark, All620DomainInstancePairsParse) {
  const std::string shared = testing::shared_dir();
  if (shared.empty()) GTEST_SKIP() << "../shared is absent";
  std::size_t pairs = 0;
  std::vector<std::string> failures;
  std::vector<std::string> expected_rejections;
  for (const auto& entry : fs::directory_iterator(fs::path(shared) / "benchmarks/ipc")) {
    if (!entry.is_directory()) continue;
    for (const fs::path& instance : pddl_files(entry.path() / "instances")) {
      ++pairs;
      try {
        const Domain domain = parse_domain_file(ipc_domain_for(entry.path(), instance).string());
        (void)parse_problem_file(domain, instance.string());
      } catch (const UndefinedPredicate& error) {
        // The published satellite time-windows instance 31 misspells its last goal
        // `(senty_image Planet154 infrared1)`: the right answer is to reject it.
        if (error.path().ends_with("satellite-time-time-windows-strips/instances/instance-31.pddl") &&
            error.line() == 24852 && error.col() == 3) {
          expected_rejections.push_back(error.what());
        } else {
          failures.push_back(error.what());
        }
      } catch (const InputError& error) {
        failures.push_back(error.what());
      }
    }
  }
  EXPECT_EQ(pairs, 620U);
  EXPECT_EQ(expected_rejections.size(), 1U);
  EXPECT_TRUE(failures.empty()) << failures.size() << " failed, first: " << failures.front();
}

}  // namespace
}  // namespace dartplan::pddl
