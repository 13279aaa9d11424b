// The relaxed heuristics' bookkeeping (src/solve/search): counts kept along a reference state
// and arrays reset along what the last evaluation reached must give what a computation from
// scratch gives, whatever states come in whatever order.

#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <random>
#include <string>

#include "dartplan/ground/grounder.hpp"
#include "dartplan/ground/simplifier.hpp"
#include "solve/search/group_estimates.hpp"
#include "solve/search/macro_task.hpp"
#include "solve/search/need_counts.hpp"
#include "solve/search/relaxed_duration.hpp"
#include "solve/search/relaxed_heuristic.hpp"
#include "support/pddl_fixtures.hpp"
#include "support/random_routes.hpp"

namespace dartplan::testing {
namespace {

using solve::search::MacroId;
using solve::search::State;

struct Loaded {
  pddl::Domain domain;
  pddl::Problem problem;
  ground::GroundTask task;
};

std::unique_ptr<Loaded> load(std::uint64_t seed) {
  auto l = std::make_unique<Loaded>();
  l->domain = pddl::parse_domain_file(source_dir() + "/domains/railway/domain.pddl");
  l->problem = pddl::parse_problem_text(l->domain, random_route_problem(seed));
  l->task = ground::simplify(ground::ground(l->domain, l->problem));
  return l;
}

// From the initial state, states a few atoms away (the counts move along) and many atoms away
// (the reference moves to the state), in a random walk.
std::vector<State> walk(const solve::search::MacroTask& macros, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  const std::size_t atoms = macros.task().atoms.size();
  std::vector<State> out{macros.initial_state()};
  for (int i = 0; i < 60; ++i) {
    State s = out.back();
    const std::size_t flips = i % 10 == 9 ? atoms : 1 + random() % 6;
    for (std::size_t f = 0; f < flips; ++f) {
      const ground::AtomId a{random() % atoms};
      solve::search::set(s, a, !solve::search::test(s, a));
    }
    out.push_back(i % 7 == 6 ? macros.initial_state() : s);
  }
  return out;
}

TEST(NeedCounts, AgreeWithCountingEveryStateFromScratch) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const auto loaded = load(seed);
    const solve::search::MacroTask macros(loaded->task);
    solve::search::NeedCounts counts(macros);
    IdVector<MacroId, std::uint32_t> lacking;
    for (const State& s : walk(macros, seed)) {
      counts.lacking(s, lacking);
      ASSERT_EQ(lacking.size(), macros.macros().size());
      for (const MacroId m : macros.macros().ids()) {
        std::uint32_t expected = 0;
        for (const ground::AtomId a : macros.macro(m).relaxed_needs) expected += solve::search::test(s, a) ? 0 : 1;
        ASSERT_EQ(lacking[m], expected) << "seed " << seed << ", macro " << m.index();
      }
    }
  }
}

// A heuristic object that has evaluated other states gives what a fresh one gives.
TEST(RelaxedHeuristics, GiveWhatAFreshEvaluationGivesAfterOtherStates) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const auto loaded = load(seed);
    const solve::search::MacroTask macros(loaded->task);
    const std::vector<ground::Conjunction>& goals = loaded->task.goal;
    solve::search::RelaxedHeuristic ff(macros);
    solve::search::RelaxedDuration duration(macros);
    int reachable = 0;
    for (const State& s : walk(macros, seed)) {
      solve::search::RelaxedHeuristic fresh_ff(macros);
      solve::search::RelaxedDuration fresh_duration(macros);
      const std::optional<std::uint64_t> expected_ff = fresh_ff.relaxed_plan(s, goals, nullptr);
      const std::optional<std::int64_t> expected_duration = fresh_duration.time_to_goal(s, goals);
      EXPECT_EQ(ff.relaxed_plan(s, goals, nullptr), expected_ff) << "seed " << seed;
      EXPECT_EQ(ff.h_add(s, goals), fresh_ff.h_add(s, goals)) << "seed " << seed;
      EXPECT_EQ(duration.time_to_goal(s, goals), expected_duration) << "seed " << seed;
      reachable += expected_duration.has_value() ? 1 : 0;
    }
    EXPECT_GT(reachable, 0) << "seed " << seed << ": the walk should keep some states that reach the goal";
  }
}

// Each step needs two atoms of the level before, each costing what the last step's did: h_add
// doubles the cost per level (2^k - 1 at level k), past the buckets of its queue (16384) into
// the heap beyond, and the relaxed plan is the 16 steps.
TEST(RelaxedHeuristics, AddCostsPastTheQueuesBuckets) {
  const pddl::Domain domain = pddl::parse_domain_text(R"((define (domain doubling) (:requirements :typing :durative-actions)
  (:types level)
  (:predicates (p ?l - level) (q ?l - level) (next ?l ?m - level))
  (:durative-action step :parameters (?l ?m - level) :duration (= ?duration 1)
    :condition (and (at start (p ?l)) (at start (q ?l)) (over all (next ?l ?m)))
    :effect (and (at end (p ?m)) (at end (q ?m))))))");
  std::string objects;
  std::string chain;
  for (int k = 0; k <= 16; ++k) {
    objects += " l" + std::to_string(k);
    if (k < 16) chain += " (next l" + std::to_string(k) + " l" + std::to_string(k + 1) + ")";
  }
  const pddl::Problem problem = pddl::parse_problem_text(
      domain, "(define (problem p) (:domain doubling) (:objects" + objects + " - level) (:init (p l0) (q l0)" + chain +
                  ") (:goal (p l16)))");
  const ground::GroundTask task = ground::simplify(ground::ground(domain, problem));
  const solve::search::MacroTask macros(task);
  solve::search::RelaxedHeuristic heuristic(macros);
  EXPECT_EQ(heuristic.h_add(macros.initial_state(), task.goal), std::optional<std::uint64_t>((1U << 16) - 1));
  EXPECT_EQ(heuristic.relaxed_plan(macros.initial_state(), task.goal, nullptr), std::optional<std::uint64_t>(16));
}

// The remembered estimates are the heuristics' own, asked again for the state or for one that
// differs only in atoms no macro needs and the goal does not name (which they do not read).
TEST(GroupEstimates, GiveWhatTheHeuristicsGiveForEveryStateTheyRemember) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const auto loaded = load(seed);
    const solve::search::MacroTask macros(loaded->task);
    const std::vector<ground::Literal>& goal = loaded->task.goal.front().literals;
    const std::vector<ground::Conjunction> goals{ground::Conjunction{goal, {}, {}}};
    std::vector<bool> read(loaded->task.atoms.size(), false);
    for (const solve::search::MacroAction& m : macros.macros()) {
      for (const ground::AtomId a : m.relaxed_needs) read[a.index()] = true;
    }
    for (const ground::Literal& l : goal) read[l.atom.index()] = true;
    std::vector<ground::AtomId> unread;
    for (const ground::AtomId a : loaded->task.atoms.ids()) {
      if (!read[a.index()]) unread.push_back(a);
    }
    ASSERT_FALSE(unread.empty()) << "seed " << seed << ": some atom should be only added or only read by the goal's complement";
    solve::search::GroupEstimates estimates(macros, goal);
    std::mt19937_64 random(seed);
    for (const State& visited : walk(macros, seed)) {
      State elsewhere = visited;
      for (int k = 0; k < 5; ++k) {
        const ground::AtomId a = unread[random() % unread.size()];
        solve::search::set(elsewhere, a, !solve::search::test(elsewhere, a));
      }
      for (const State& s : {visited, elsewhere, visited}) {
        solve::search::RelaxedHeuristic ff(macros);
        IdVector<MacroId, bool> marks;
        const std::optional<std::uint64_t> size = ff.relaxed_plan(s, goals, &marks, solve::search::RelaxedHeuristic::Marks::kFirstLayer);
        const auto& remembered = estimates.relaxed_plan(s);
        ASSERT_EQ(remembered.has_value(), size.has_value()) << "seed " << seed;
        if (size) {
          EXPECT_EQ(remembered->size, *size) << "seed " << seed;
          std::vector<MacroId> helpful;
          for (const MacroId m : macros.macros().ids()) {
            if (marks[m]) helpful.push_back(m);
          }
          EXPECT_EQ(remembered->helpful, helpful) << "seed " << seed;
        }
        EXPECT_EQ(estimates.time_to_goal(s), solve::search::RelaxedDuration(macros).time_to_goal(s, goals)) << "seed " << seed;
      }
    }
  }
}

}  // namespace
}  // namespace dartplan::testing
