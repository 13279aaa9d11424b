// Interchangeable objects (ground::ObjectSymmetry) and the causal encoding's use of them: which
// objects the task cannot tell apart, the renaming that orders a plan by first use, and that
// ordering them never changes the optimum.

#include <gtest/gtest.h>

#include <random>
#include <string>

#include "dartplan/encodings/registry.hpp"
#include "dartplan/ground/grounder.hpp"
#include "dartplan/ground/object_symmetry.hpp"
#include "dartplan/ground/simplifier.hpp"
#include "dartplan/solve/lower_bound.hpp"
#include "dartplan/solve/plan_validation.hpp"
#include "dartplan/solve/planner.hpp"
#include "support/pddl_fixtures.hpp"

namespace dartplan::testing {
namespace {

// One pair of hands mends sockets, each while a torch burns; a torch burns once, for a while.
std::string torches_domain(int burn, int mend) {
  return "(define (domain torches) (:requirements :typing :durative-actions)\n"
         " (:types torch socket)\n"
         " (:predicates (hands-free) (fresh ?t - torch) (burning ?t - torch) (mended ?s - socket))\n"
         " (:durative-action light :parameters (?t - torch) :duration (= ?duration " + std::to_string(burn) + ")\n"
         "   :condition (at start (fresh ?t))\n"
         "   :effect (and (at start (not (fresh ?t))) (at start (burning ?t)) (at end (not (burning ?t)))))\n"
         " (:durative-action mend :parameters (?s - socket ?t - torch) :duration (= ?duration " + std::to_string(mend) + ")\n"
         "   :condition (and (at start (hands-free)) (over all (burning ?t)))\n"
         "   :effect (and (at start (not (hands-free))) (at end (hands-free)) (at end (mended ?s)))))";
}

struct Grounded {
  pddl::Domain domain;
  pddl::Problem problem;
  ground::GroundTask task;
};

Grounded ground_text(const std::string& domain, const std::string& problem) {
  Grounded g;
  g.domain = pddl::parse_domain_text(domain);
  g.problem = pddl::parse_problem_text(g.domain, problem);
  g.task = ground::simplify(ground::ground(g.domain, g.problem));
  return g;
}

std::vector<std::vector<std::string>> class_names(const Grounded& g) {
  std::vector<std::vector<std::string>> out;
  const ground::ObjectSymmetry symmetry(g.task);
  for (const auto& members : symmetry.classes()) {
    out.emplace_back();
    for (const pddl::ObjectId o : members) out.back().push_back(g.problem.objects[o.index()].name);
  }
  return out;
}

using Names = std::vector<std::vector<std::string>>;

TEST(ObjectSymmetry, FindsTorchesAndSocketsTheTaskCannotTellApart) {
  const Grounded g = ground_text(torches_domain(5, 2), R"((define (problem p) (:domain torches)
    (:objects t1 t2 - torch s1 s2 s3 - socket)
    (:init (hands-free) (fresh t1) (fresh t2)) (:goal (and (mended s1) (mended s2) (mended s3)))))");
  EXPECT_EQ(class_names(g), (Names{{"t1", "t2"}, {"s1", "s2", "s3"}}));
}

TEST(ObjectSymmetry, KeepsApartWhatTheInitialStateOrTheGoalTellsApart) {
  // t2 burns from the start and t3 is spent; s3 need not be mended.
  const Grounded g = ground_text(torches_domain(5, 2), R"((define (problem p) (:domain torches)
    (:objects t1 t2 t3 t4 - torch s1 s2 s3 - socket)
    (:init (hands-free) (fresh t1) (burning t2) (fresh t4)) (:goal (and (mended s1) (mended s2)))))");
  EXPECT_EQ(class_names(g), (Names{{"t1", "t4"}, {"s1", "s2"}}));
}

TEST(ObjectSymmetry, RenamesAPlanIntoOrderOfFirstUse) {
  const Grounded g = ground_text(torches_domain(5, 2), R"((define (problem p) (:domain torches)
    (:objects t1 t2 - torch s1 s2 - socket)
    (:init (hands-free) (fresh t1) (fresh t2)) (:goal (and (mended s1) (mended s2)))))");
  const ground::ObjectSymmetry symmetry(g.task);
  auto find = [&](const std::string& name) {
    for (const ground::ActionId a : g.task.actions.ids()) {
      if (ground::action_name(g.task, g.task.action(a)) == name) return a;
    }
    ADD_FAILURE() << "no action " << name;
    return ground::ActionId{};
  };
  // t2 lit first and s2 mended first: both are renamed to the first of their class.
  const std::vector<std::pair<ground::ActionId, std::int64_t>> plan{
      {find("(light t2)"), 0}, {find("(mend s2 t2)"), 1}, {find("(mend s1 t2)"), 2002}};
  const std::vector<pddl::ObjectId> renaming = symmetry.first_use_order(plan);
  std::vector<std::string> renamed;
  for (const auto& [action, start] : plan) {
    const std::optional<ground::ActionId> image = symmetry.image(action, renaming);
    ASSERT_TRUE(image);
    renamed.push_back(ground::action_name(g.task, g.task.action(*image)));
  }
  EXPECT_EQ(renamed, (std::vector<std::string>{"(light t1)", "(mend s1 t1)", "(mend s2 t1)"}));
}

// The hands are a unary resource and every goal atom is added only by holders: the jobs add up.
TEST(OneMachine, GoalAtomsOnlyHoldersAddQueueOnTheResource) {
  const Grounded g = ground_text(torches_domain(5, 2), R"((define (problem p) (:domain torches)
    (:objects t1 t2 - torch s1 s2 s3 - socket)
    (:init (hands-free) (fresh t1) (fresh t2)) (:goal (and (mended s1) (mended s2) (mended s3)))))");
  const solve::EarliestTimes earliest = solve::earliest_times(g.task, 1);
  const std::optional<solve::ResourceBound> bound = solve::resource_lower_bound(g.task, earliest.happenings, 1);
  ASSERT_TRUE(bound);
  EXPECT_EQ(bound->jobs, 3U);
  EXPECT_GE(bound->makespan, 6002);  // three mends of 2 and two ε gaps
}

// The order of first use binds only where its literal is assumed: the search for a first plan
// goes without it, proofs and plans renamed into that order with it.
TEST(ObjectSymmetry, TheCausalEncodingOrdersObjectsOnlyUnderItsLiteral) {
  const Grounded g = ground_text(torches_domain(5, 2), R"((define (problem p) (:domain torches)
    (:objects t1 t2 - torch s1 - socket)
    (:init (hands-free) (fresh t1) (fresh t2)) (:goal (mended s1))))");
  auto find = [&](const std::string& name) {
    for (const ground::ActionId a : g.task.actions.ids()) {
      if (ground::action_name(g.task, g.task.action(a)) == name) return a;
    }
    ADD_FAILURE() << "no action " << name;
    return ground::ActionId{};
  };
  encodings::EncodingOptions options;
  options.interchangeable = ground::ObjectSymmetry(g.task).classes();
  ASSERT_EQ(options.interchangeable.size(), 1U);
  z3::context context;
  z3::solver solver(context);
  const auto encoding = encodings::make_encoding("causal", g.task, context, solver, options);
  encoding->add_step();
  ASSERT_TRUE(encoding->ordering_literal());
  // t2 where the order wants t1.
  z3::expr_vector assumptions = encoding->plan_literals({{find("(light t2)"), 0, 5000}, {find("(mend s1 t2)"), 1, 2000}});
  assumptions.push_back(encoding->horizon_literal());
  EXPECT_EQ(solver.check(assumptions), z3::sat);
  assumptions.push_back(*encoding->ordering_literal());
  EXPECT_EQ(solver.check(assumptions), z3::unsat);
}

solve::SolveResult solve_causal(const Grounded& g, bool order) {
  solve::SolveOptions options;
  options.time_limit_seconds = 3;
  options.encoding = "causal";
  options.search_first = false;  // the encoding alone
  options.order_interchangeable_objects = order;
  solve::SolveObserver quiet;
  solve::Planner planner(g.task, options, quiet, solve::validating_checker(g.domain, g.problem, g.task, options.epsilon));
  return planner.solve();
}

bool proven(const solve::SolveResult& r) {
  return r.outcome == solve::Outcome::kPlan &&
         (r.status == solve::MakespanStatus::kOptimal || r.status == solve::MakespanStatus::kOptimalForHorizon);
}

// Random torch tasks, some torches burning or spent from the start, some sockets mended or not
// wanted: the causal encoding's optimum (one copy per action) is the same with the objects
// ordered by first use as without, and every plan is validated as printed.
TEST(ObjectSymmetry, OrderingInterchangeableObjectsKeepsTheOptimumOfRandomTasks) {
  std::mt19937 random(2026);
  std::size_t compared = 0;
  std::size_t with_classes = 0;
  for (int trial = 0; trial < 24; ++trial) {
    const int torches = 1 + static_cast<int>(random() % 3);
    const int sockets = 1 + static_cast<int>(random() % 4);
    std::string objects;
    std::string init = "(hands-free)";
    std::string goal;
    for (int t = 1; t <= torches; ++t) {
      objects += " t" + std::to_string(t);
      const unsigned kind = random() % 4;
      if (kind == 0) init += " (burning t" + std::to_string(t) + ")";
      if (kind >= 2) init += " (fresh t" + std::to_string(t) + ")";
    }
    objects += " - torch";
    for (int s = 1; s <= sockets; ++s) {
      objects += " s" + std::to_string(s);
      if (random() % 4 != 0) goal += " (mended s" + std::to_string(s) + ")";
    }
    if (goal.empty()) goal = " (mended s1)";
    objects += " - socket";
    const Grounded g = ground_text(torches_domain(3 + static_cast<int>(random() % 5), 1 + static_cast<int>(random() % 3)),
                                   "(define (problem p) (:domain torches) (:objects" + objects + ") (:init " + init +
                                       ") (:goal (and" + goal + ")))");
    if (!ground::ObjectSymmetry(g.task).classes().empty()) ++with_classes;
    const solve::SolveResult ordered = solve_causal(g, true);
    const solve::SolveResult plain = solve_causal(g, false);
    ASSERT_EQ(ordered.outcome, plain.outcome) << "trial " << trial << ": " << ordered.reason << " / " << plain.reason;
    if (proven(ordered) && proven(plain)) {
      EXPECT_EQ(ordered.plan.makespan, plain.plan.makespan) << "trial " << trial;
      ++compared;
    }
  }
  EXPECT_GE(with_classes, 12U);
  EXPECT_GE(compared, 18U);
}

}  // namespace
}  // namespace dartplan::testing
