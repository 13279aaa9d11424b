// One fixture per construct of a PDDL 2.1 problem, asserting on the parsed structure.

#include <gtest/gtest.h>

#include "dartplan/io/pddl_printer.hpp"
#include "dartplan/pddl/parser.hpp"
#include "support/pddl_fixtures.hpp"

namespace dartplan::pddl {
namespace {

class ProblemParser : public ::testing::Test {
 protected:
  Problem parse(const std::string& body) {
    return parse_problem_text(domain_, "(define (problem p) (:domain logistics) " + body + ")");
  }
  std::string goal_text(const Problem& problem) const {
    return io::PddlPrinter(domain_, problem.objects, &problem.goal_variables).condition(problem.goal);
  }

  Domain domain_ = parse_domain_text(testing::kLogisticsDomain);
};

TEST_F(ProblemParser, ObjectsFollowTheDomainConstants) {
  const Problem problem = parse("(:objects t1 t2 - truck p1 - package l1 l2 - location c - city) (:goal (and))");
  EXPECT_EQ(problem.name, "p");
  EXPECT_EQ(problem.domain_name, "logistics");
  EXPECT_EQ(problem.num_constants, 1U);
  ASSERT_EQ(problem.objects.size(), 7U);
  EXPECT_EQ(problem.objects[0].name, "hub");
  EXPECT_EQ(problem.objects[1].name, "t1");
  EXPECT_EQ(domain_.type_name(problem.objects[3].types), "package");
  EXPECT_EQ(problem.object_index.find("l2")->index(), 5U);
}

TEST_F(ProblemParser, InitFactsNumericValuesAndTimedLiterals) {
  const Problem problem = parse(R"(
    (:objects t1 - truck l1 - location)
    (:init (at t1 l1) (link l1 hub) (ready)
           (= (distance l1 hub) 12.5) (= (speed t1) 2) (= (total-cost) 0)
           (at 10.5 (ready)) (at 20 (not (link l1 hub))))
    (:goal (at t1 hub)))");
  ASSERT_EQ(problem.init_facts.size(), 3U);
  EXPECT_EQ(domain_.predicates[problem.init_facts[0].predicate.index()].name, "at");
  EXPECT_EQ(problem.init_facts[1].args[1].object_id().index(), 0U);  // hub, a domain constant
  ASSERT_EQ(problem.init_values.size(), 3U);
  EXPECT_DOUBLE_EQ(problem.init_values[0].value.value, 12.5);
  EXPECT_EQ(problem.init_values[0].value.text, "12.5");
  EXPECT_TRUE(problem.init_values[2].fluent.args.empty());
  ASSERT_EQ(problem.timed_literals.size(), 2U);
  EXPECT_DOUBLE_EQ(problem.timed_literals[0].time.value, 10.5);
  EXPECT_TRUE(problem.timed_literals[0].positive);
  EXPECT_FALSE(problem.timed_literals[1].positive);
  EXPECT_EQ(domain_.predicates[problem.timed_literals[1].atom.predicate.index()].name, "link");
}

TEST_F(ProblemParser, QuantifiedAndNumericGoals) {
  const Problem problem = parse(R"(
    (:objects t1 - truck p1 p2 - package)
    (:goal (and (forall (?p - package) (at ?p hub)) (exists (?t - truck) (in p1 ?t))
                (> (fuel t1) 0) (not (= p1 p2)))))");
  EXPECT_EQ(problem.goal_variables.size(), 2U);
  EXPECT_EQ(goal_text(problem),
            "(and (forall (?p - package) (at ?p hub)) (exists (?t - truck) (in p1 ?t)) "
            "(> (fuel t1) 0) (not (= p1 p2)))");
}

TEST_F(ProblemParser, Metrics) {
  const Problem minimize = parse("(:goal (ready)) (:metric minimize (total-time))");
  ASSERT_TRUE(minimize.metric.has_value());
  EXPECT_TRUE(minimize.metric->minimize);
  EXPECT_EQ(minimize.metric->expression.kind, NumericExpr::Kind::kTotalTime);

  const Problem weighted = parse(
      "(:objects t1 - truck) (:goal (ready)) (:metric maximize (+ (* 4 total-time) (* 0.5 (fuel t1))))");
  EXPECT_FALSE(weighted.metric->minimize);
  EXPECT_EQ(io::PddlPrinter(domain_, weighted.objects).numeric(weighted.metric->expression),
            "(+ (* 4 (total-time)) (* 0.5 (fuel t1)))");

  EXPECT_FALSE(parse("(:goal (ready))").metric.has_value());
}

TEST_F(ProblemParser, ProblemRequirementsAndObjectsWithTwoTypes) {
  const Domain domain = parse_domain_text(
      "(define (domain k) (:types kiln8 kiln20) (:predicates (small ?k - kiln8) (big ?k - kiln20)))");
  const Problem problem = parse_problem_text(domain, R"((define (problem q) (:domain k)
      (:requirements :typing) (:objects kiln0 - kiln8 kiln0 - kiln20)
      (:init (small kiln0) (big kiln0)) (:goal (and))))");
  EXPECT_TRUE(problem.requirements.has(Requirement::kTyping));
  ASSERT_EQ(problem.objects.size(), 1U);
  EXPECT_EQ(problem.objects[0].types.size(), 2U);
}

// A problem in the standard section order is read section by section as it is lexed (so that
// large ones never exist as one tree); out of that order, from the tree. Both readings agree,
// and errors name the same places.
TEST_F(ProblemParser, ReadWhileLexedOrFromTheTreeAlike) {
  const std::string objects = "(:objects t1 t2 - truck p1 - package l1 l2 - location c)";
  const std::string init = "(:init (at t1 l1) (at t2 hub) (link l1 l2) (ready) (= (speed t1) 2))";
  const std::string goal = "(:goal (at t1 hub))";
  const Problem in_order = parse("(:requirements :typing) " + objects + " " + init + " " + goal);
  const Problem shuffled = parse_problem_text(
      domain_, "(define (problem p) " + init + " " + goal + " " + objects + " (:domain logistics) (:requirements :typing))");
  ASSERT_EQ(in_order.objects.size(), shuffled.objects.size());
  for (std::size_t i = 0; i < in_order.objects.size(); ++i) {
    EXPECT_EQ(in_order.objects[i].name, shuffled.objects[i].name);
    EXPECT_EQ(in_order.objects[i].types, shuffled.objects[i].types);
  }
  EXPECT_EQ(domain_.type_name(in_order.objects.back().types), "object");
  ASSERT_EQ(in_order.init_facts.size(), 4U);
  ASSERT_EQ(shuffled.init_facts.size(), 4U);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(in_order.init_facts[i].predicate, shuffled.init_facts[i].predicate);
    ASSERT_EQ(in_order.init_facts[i].args.size(), shuffled.init_facts[i].args.size());
    for (std::size_t k = 0; k < in_order.init_facts[i].args.size(); ++k) {
      EXPECT_EQ(in_order.init_facts[i].args[k].id, shuffled.init_facts[i].args[k].id);
    }
  }
  EXPECT_EQ(in_order.init_values.size(), 1U);
  EXPECT_EQ(shuffled.requirements.declared, in_order.requirements.declared);

  // An undefined object in the init is found before the rest of the file is read, and named at
  // its own place either way.
  for (const std::string& text : {std::string("(define (problem p) (:domain logistics) (:objects t1 - truck) (:init (at t1 nowhere)) (:goal (ready)))"),
                                  std::string("(define (problem p) (:init (at t1 nowhere)) (:objects t1 - truck) (:domain logistics) (:goal (ready)))")}) {
    try {
      (void)parse_problem_text(domain_, text);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const UndefinedObject& error) {
      EXPECT_EQ(error.col(), text.find("nowhere") + 1) << error.what();
    }
  }
  EXPECT_THROW((void)parse("(:objects t1 -) (:goal (ready))"), SyntaxError);
  EXPECT_THROW((void)parse("(:objects - truck) (:goal (ready))"), SyntaxError);
}

}  // namespace
}  // namespace dartplan::pddl
