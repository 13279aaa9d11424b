// The grounder against the brute-force reference on small fixtures: the same ground actions,
// reached in the same layers, and the same reachable atoms.

#include <gtest/gtest.h>

#include <map>
#include <string>

#include "dartplan/ground/grounder.hpp"
#include "ground/reference_grounder.hpp"
#include "support/pddl_fixtures.hpp"

namespace dartplan::testing {
namespace {

struct Fixture {
  const char* domain;   // under tests/fixtures/grounding/, or a path from the project root
  const char* problem;
};

std::string fixture_path(const std::string& name) {
  if (name.find('/') != std::string::npos) return source_dir() + "/" + name;
  return source_dir() + "/tests/fixtures/grounding/" + name;
}

class ReferenceComparison : public ::testing::TestWithParam<Fixture> {};

TEST_P(ReferenceComparison, SameActionsLayersAndAtoms) {
  const pddl::Domain domain = pddl::parse_domain_file(fixture_path(GetParam().domain));
  const pddl::Problem problem = pddl::parse_problem_file(domain, fixture_path(GetParam().problem));
  const ground::GroundTask task = ground::ground(domain, problem);
  const ReferenceGrounding expected = ReferenceGrounder(domain, problem).run();

  std::map<std::string, ReferenceGrounding::Layers> actions;
  for (const ground::GroundAction& action : task.actions) {
    const ReferenceGrounding::Layers layers{task.happening(action.start).layer, task.happening(action.end).layer};
    const auto [it, inserted] = actions.try_emplace(ground::action_name(task, action), layers);
    if (!inserted) {
      it->second.start = std::min(it->second.start, layers.start);
      it->second.end = std::min(it->second.end, layers.end);
    }
  }
  ASSERT_FALSE(expected.actions.empty()) << "a fixture that grounds to nothing tests nothing";
  for (const auto& [name, layers] : expected.actions) {
    const auto it = actions.find(name);
    if (it == actions.end()) {
      ADD_FAILURE() << "missing " << name;
      continue;
    }
    EXPECT_EQ(it->second.start, layers.start) << name << " start layer";
    EXPECT_EQ(it->second.end, layers.end) << name << " end layer";
  }
  for (const auto& [name, layers] : actions) {
    EXPECT_EQ(expected.actions.count(name), 1U) << "extra " << name;
  }

  std::map<std::string, std::uint32_t> reachable;
  for (const ground::GroundAtom& atom : task.atoms) {
    if (atom.reachable()) reachable.emplace(ground::atom_name(task, atom), atom.layer);
  }
  for (const auto& [name, layer] : reachable) {
    const auto it = expected.atoms.find(name);
    ASSERT_NE(it, expected.atoms.end()) << name << " is reachable only for the grounder";
    EXPECT_EQ(layer, it->second) << name;
  }
  for (const std::string& name : expected.supported_atoms) {
    EXPECT_EQ(reachable.count(name), 1U) << name << " is initial or added by a kept action, but not in the task";
  }
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures, ReferenceComparison,
    ::testing::Values(Fixture{"hierarchy-domain.pddl", "hierarchy-problem.pddl"},
                      Fixture{"either-domain.pddl", "either-problem.pddl"},
                      Fixture{"negative-domain.pddl", "negative-problem.pddl"},
                      Fixture{"quantifiers-domain.pddl", "quantifiers-problem.pddl"},
                      Fixture{"disjunction-domain.pddl", "disjunction-problem.pddl"},
                      Fixture{"conditional-domain.pddl", "conditional-problem.pddl"},
                      Fixture{"tils-domain.pddl", "tils-problem.pddl"},
                      Fixture{"numeric-domain.pddl", "numeric-problem.pddl"},
                      Fixture{"concurrency-domain.pddl", "concurrency-problem.pddl"},
                      Fixture{"overall-domain.pddl", "overall-problem.pddl"},
                      Fixture{"domains/railway/domain.pddl", "railway-small-problem.pddl"},
                      Fixture{"domains/railway/domain.pddl", "problems/railway/example.pddl"}),
    [](const ::testing::TestParamInfo<Fixture>& param) {
      std::string name = std::string(param.param.problem);
      name = name.substr(name.rfind('/') + 1);
      name = name.substr(0, name.find('.'));
      for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
      return name;
    });

}  // namespace
}  // namespace dartplan::testing
