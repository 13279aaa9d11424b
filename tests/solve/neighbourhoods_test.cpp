// Large-neighbourhood search's split of a plan into groups: which group a shared step (a
// turnout) belongs to, so that replanning a group frees the steps that served it and only those.

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "dartplan/ground/grounder.hpp"
#include "dartplan/ground/simplifier.hpp"
#include "solve/improve/neighbourhoods.hpp"
#include "support/pddl_fixtures.hpp"

namespace dartplan::testing {
namespace {

// A step of the action so named, from `start`, lasting 1.
solve::TimedStep step_named(const ground::GroundTask& task, const std::string& name, std::int64_t start) {
  for (const ground::ActionId a : task.actions.ids()) {
    if (ground::action_name(task, task.action(a)) == name) return solve::TimedStep{a, start, 1'000};
  }
  ADD_FAILURE() << "no action " << name;
  return solve::TimedStep{};
}

// A point thrown to y, back to x for train b, and to y again for train a: the first throw
// served the throw back (which reads it) and so b, not a, which reads the third throw's y. Read
// past the throw back, the first throw went to a: replanning b alone then left the throw back
// without the y it needs.
TEST(Neighbourhoods, AThrowOverwrittenBeforeAnyTrainReadsItServesTheStepThatReadsIt) {
  const pddl::Domain domain = pddl::parse_domain_text(R"((define (domain points) (:requirements :typing :durative-actions)
  (:types train point place)
  (:predicates (at ?t - train ?p - place) (set ?s - point ?p - place))
  (:durative-action throw :parameters (?s - point ?from ?to - place) :duration (= ?duration 1)
    :condition (at start (set ?s ?from))
    :effect (and (at start (not (set ?s ?from))) (at end (set ?s ?to))))
  (:durative-action drive :parameters (?t - train ?from ?to - place ?s - point) :duration (= ?duration 1)
    :condition (and (at start (at ?t ?from)) (over all (set ?s ?to)))
    :effect (and (at start (not (at ?t ?from))) (at end (at ?t ?to))))))");
  const pddl::Problem problem = pddl::parse_problem_text(domain, R"((define (problem p) (:domain points)
  (:objects a b - train s - point home-a home-b x y - place)
  (:init (at a home-a) (at b home-b) (set s x))
  (:goal (and (at a y) (at b x)))))");
  const ground::GroundTask task = ground::simplify(ground::ground(domain, problem));
  auto step = [&](const std::string& name, std::int64_t start) { return step_named(task, name, start); };
  solve::TimedPlan plan;
  plan.steps = {step("(throw s x y)", 0), step("(throw s y x)", 2'000), step("(drive b home-b x s)", 3'500),
                step("(throw s x y)", 5'000), step("(drive a home-a y s)", 6'500)};
  plan.makespan = 7'500;
  const solve::Neighbourhoods neighbourhoods(task);
  ASSERT_EQ(neighbourhoods.groups(), 2U);
  const std::size_t a = task.problem->objects[neighbourhoods.objects()[0].index()].name == "a" ? 0 : 1;
  const std::size_t b = 1 - a;
  const std::vector<std::optional<std::size_t>> expected = {b, b, b, a, a};
  EXPECT_EQ(neighbourhoods.owners(plan), expected);
}

// Trains a, b and c each drive onto the place the one before leaves (b waits for a to leave x,
// c for b to leave w), d drives on its own: c was held up by b, nearest, then a; b by a; a and
// d by nobody.
TEST(Neighbourhoods, TheGroupsHoldingOneUpAreThoseItsStartsWaitedFor) {
  const pddl::Domain domain = pddl::parse_domain_text(R"((define (domain line) (:requirements :typing :durative-actions)
  (:types train place)
  (:predicates (at ?t - train ?p - place) (clear ?p - place))
  (:durative-action drive :parameters (?t - train ?from ?to - place) :duration (= ?duration 1)
    :condition (and (at start (at ?t ?from)) (at start (clear ?to)))
    :effect (and (at start (not (at ?t ?from))) (at start (not (clear ?to))) (at end (at ?t ?to)) (at end (clear ?from))))))");
  const pddl::Problem problem = pddl::parse_problem_text(domain, R"((define (problem p) (:domain line)
  (:objects a b c d - train u v w x y z - place)
  (:init (at a x) (at b w) (at c v) (at d u) (clear y) (clear z))
  (:goal (and (at a y) (at b x) (at c w) (at d z)))))");
  const ground::GroundTask task = ground::simplify(ground::ground(domain, problem));
  auto step = [&](const std::string& name, std::int64_t start) { return step_named(task, name, start); };
  solve::TimedPlan plan;
  plan.steps = {step("(drive a x y)", 0), step("(drive d u z)", 0), step("(drive b w x)", 1'001),
                step("(drive c v w)", 2'002)};
  plan.makespan = 3'002;
  const solve::Neighbourhoods neighbourhoods(task);
  ASSERT_EQ(neighbourhoods.groups(), 4U);
  auto group = [&](const std::string& train) {
    for (std::size_t g = 0; g < neighbourhoods.groups(); ++g) {
      if (task.problem->objects[neighbourhoods.objects()[g].index()].name == train) return g;
    }
    ADD_FAILURE() << "no group " << train;
    return std::size_t{0};
  };
  const std::vector<std::optional<std::size_t>> owner = neighbourhoods.owners(plan);
  EXPECT_EQ(neighbourhoods.holding_up(plan, owner, group("c")), (std::vector<std::size_t>{group("b"), group("a")}));
  EXPECT_EQ(neighbourhoods.holding_up(plan, owner, group("b")), (std::vector<std::size_t>{group("a")}));
  EXPECT_TRUE(neighbourhoods.holding_up(plan, owner, group("a")).empty());
  EXPECT_TRUE(neighbourhoods.holding_up(plan, owner, group("d")).empty());
}

}  // namespace
}  // namespace dartplan::testing
