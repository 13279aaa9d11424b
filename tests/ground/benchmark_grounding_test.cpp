// Grounding the real files: all 200 published railway instances with both domains, and the
// first instance of every IPC temporal domain, whose support is pinned here domain by domain.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>

#include "dartplan/ground/grounder.hpp"
#include "support/pddl_fixtures.hpp"

namespace dartplan::testing {
namespace {

namespace fs = std::filesystem;

TEST(BenchmarkGrounding, AllPublishedRailwayInstancesGroundWithAReachableGoal) {
  const std::string shared = shared_dir();
  if (shared.empty()) GTEST_SKIP() << "../shared is absent";
  const fs::path railway = fs::path(shared) / "benchmarks/railway";
  std::size_t grounded = 0;
  for (const std::string& domain_file : {source_dir() + "/domains/railway/domain.pddl", (railway / "domain.pddl").string()}) {
    const pddl::Domain domain = pddl::parse_domain_file(domain_file);
    for (int n = 1; n <= 200; ++n) {
      const fs::path file = railway / (n <= 100 ? "nominal" : "disrupted") / ("p" + std::to_string(n) + ".pddl");
      const pddl::Problem problem = pddl::parse_problem_file(domain, file.string());
      ground::GroundingStats stats;
      const ground::GroundTask task = ground::ground(domain, problem, &stats);
      EXPECT_TRUE(task.solvable_in_relaxation()) << file;
      EXPECT_FALSE(task.actions.empty()) << file;
      EXPECT_TRUE(stats.warnings.empty()) << file << ": " << stats.warnings.front().message;
      ++grounded;
    }
  }
  EXPECT_EQ(grounded, 400U);
}

TEST(BenchmarkGrounding, FirstInstanceOfEveryIpcDomain) {
  const std::string shared = shared_dir();
  if (shared.empty()) GTEST_SKIP() << "../shared is absent";
  // Every domain grounds. Rovers and zenotravel recharge and refuel to a level: their durations
  // stay read from the state (energy, fuel) where the action starts. Airport's implications over
  // all segments, guarded by their static antecedents, do not split.
  const std::set<std::string> state_durations{"ipc-2002-rovers-time-automatic", "ipc-2002-zenotravel-time-automatic"};
  std::size_t domains = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(shared) / "benchmarks/ipc")) {
    if (!entry.is_directory()) continue;
    const std::string name = entry.path().filename().string();
    const fs::path domain_file = fs::is_directory(entry.path() / "domains") ? entry.path() / "domains/domain-1.pddl"
                                                                            : entry.path() / "domain.pddl";
    const pddl::Domain domain = pddl::parse_domain_file(domain_file.string());
    const pddl::Problem problem = pddl::parse_problem_file(domain, (entry.path() / "instances/instance-1.pddl").string());
    ++domains;
    const ground::GroundTask task = ground::ground(domain, problem);
    EXPECT_FALSE(task.actions.empty()) << name;
    EXPECT_TRUE(task.solvable_in_relaxation()) << name;
    const bool by_state = std::any_of(task.actions.begin(), task.actions.end(),
                                      [](const ground::GroundAction& a) { return a.duration.depends_on_state(); });
    EXPECT_EQ(by_state, state_durations.count(name) == 1) << name;
  }
  EXPECT_EQ(domains, 27U);
}

}  // namespace
}  // namespace dartplan::testing
