// The Gantt chart: a row per vehicle and junction, a bar per action (two for a haul).

#include <gtest/gtest.h>

#include <string>

#include "dartplan/railway/gantt.hpp"
#include "dartplan/validate/plan.hpp"
#include "support/pddl_fixtures.hpp"

namespace dartplan::testing {
namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(Gantt, DrawsTheSixPointPlanWithARowPerTrainAndJunction) {
  const pddl::Domain domain = pddl::parse_domain_file(source_dir() + "/domains/railway/domain.pddl");
  const pddl::Problem problem = pddl::parse_problem_file(domain, source_dir() + "/problems/railway/example.pddl");
  const validate::Plan plan = validate::parse_plan_text(domain, problem,
                                                        "0.000: (drive-train t1 a b broad) [60.000]\n"
                                                        "0.000: (turnout e d c) [1.000]\n"
                                                        "1.001: (drive-train t2 f e meter) [36.364]\n"
                                                        "70.002: (turnout b d c) [1.000]\n"
                                                        "70.002: (board-passengers t1 s1 d) [2.000]\n");
  const std::string svg = railway::gantt_svg(domain, problem, plan);
  EXPECT_EQ(svg.rfind("<svg", 0), 0U);
  EXPECT_EQ(count(svg, "<title>"), 5U);  // one bar per action
  // Rows: trains first, then junctions, each labelled once.
  const std::size_t t1 = svg.find(">t1</text>"), t2 = svg.find(">t2</text>"), b = svg.find(">b</text>");
  ASSERT_NE(t1, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  EXPECT_LT(t1, t2);
  EXPECT_LT(t2, b);
  EXPECT_NE(svg.find("(board-passengers t1 s1 d)"), std::string::npos);  // the tooltip
  EXPECT_NE(svg.find("makespan 72.002"), std::string::npos);
}

TEST(Gantt, AHaulShowsOnTheEngineAndTheTrain) {
  const pddl::Domain domain = pddl::parse_domain_file(source_dir() + "/domains/railway/domain.pddl");
  const pddl::Problem problem = pddl::parse_problem_file(domain, source_dir() + "/tests/fixtures/railway/engine-leaves-train.pddl");
  const validate::Plan plan = validate::parse_plan_text(domain, problem, "15.002: (drive-assisted-train e1 t1 p q broad) [10.000]\n");
  const std::string svg = railway::gantt_svg(domain, problem, plan);
  EXPECT_EQ(count(svg, "<title>"), 2U);
  EXPECT_NE(svg.find(">e1</text>"), std::string::npos);
  EXPECT_NE(svg.find(">t1</text>"), std::string::npos);
}

// Any domain can be drawn: its own "drive" with one argument is a bar, not an index past the end.
TEST(Gantt, DrawsOtherDomainsWhateverTheirActionsArguments) {
  const pddl::Domain domain = pddl::parse_domain_text(R"((define (domain d) (:requirements :durative-actions :typing)
  (:types c) (:predicates (at ?x - c) (done ?x - c))
  (:durative-action drive :parameters (?x - c) :duration (= ?duration 2) :condition (at start (at ?x))
    :effect (at end (done ?x)))))");
  const pddl::Problem problem =
      pddl::parse_problem_text(domain, "(define (problem p) (:domain d) (:objects a - c) (:init (at a)) (:goal (done a)))");
  const std::string svg =
      railway::gantt_svg(domain, problem, validate::parse_plan_text(domain, problem, "0.000: (drive a) [2.000]\n"));
  EXPECT_EQ(count(svg, "<title>"), 1U);
  EXPECT_NE(svg.find(">a</text>"), std::string::npos);
}

// The fill of the first bar whose tooltip names `action`.
std::string fill_of(const std::string& svg, const std::string& action) {
  const std::size_t title = svg.find(": (" + action + " ");
  const std::size_t fill = svg.rfind("fill=\"", title);
  return svg.substr(fill + 6, 7);
}

TEST(Gantt, ColoursAnActionAlikeInEveryChartOfTheDomain) {
  const pddl::Domain domain = pddl::parse_domain_file(source_dir() + "/domains/railway/domain.pddl");
  const pddl::Problem problem = pddl::parse_problem_file(domain, source_dir() + "/problems/railway/example.pddl");
  // One chart starts with a turnout, the other with a drive: the order of first use differs.
  const std::string turnout_first = railway::gantt_svg(
      domain, problem,
      validate::parse_plan_text(domain, problem, "0.000: (turnout e d c) [1.000]\n1.001: (drive-train t2 f e meter) [36.364]\n"));
  const std::string drive_first =
      railway::gantt_svg(domain, problem, validate::parse_plan_text(domain, problem, "0.000: (drive-train t1 a b broad) [60.000]\n"));
  EXPECT_EQ(fill_of(turnout_first, "drive-train"), fill_of(drive_first, "drive-train"));
  EXPECT_NE(fill_of(turnout_first, "drive-train"), fill_of(turnout_first, "turnout"));
  EXPECT_NE(drive_first.find(">to b</text>"), std::string::npos);  // the drive's destination
  EXPECT_NE(drive_first.find(">minutes</text>"), std::string::npos);
}

TEST(Gantt, OtherDomainsGetTheirArgumentsAsLabelsAndNoUnit) {
  const pddl::Domain domain = pddl::parse_domain_text(R"((define (domain d) (:requirements :durative-actions :typing)
  (:types c) (:predicates (at ?x ?y - c))
  (:durative-action drive :parameters (?x ?from ?to - c) :duration (= ?duration 300) :condition (at start (at ?x ?from))
    :effect (and (at start (not (at ?x ?from))) (at end (at ?x ?to))))))");
  std::string objects, init, plan;
  for (int i = 0; i < 25; ++i) {
    objects += " v" + std::to_string(i);
    init += " (at v" + std::to_string(i) + " a)";
    plan += "0.000: (drive v" + std::to_string(i) + " a b) [300.000]\n";
  }
  const pddl::Problem problem = pddl::parse_problem_text(
      domain, "(define (problem p) (:domain d) (:objects a b" + objects + " - c) (:init" + init + ") (:goal (at v0 b)))");
  const std::string svg = railway::gantt_svg(domain, problem, validate::parse_plan_text(domain, problem, plan));
  EXPECT_EQ(svg.find("minutes"), std::string::npos);
  EXPECT_NE(svg.find(">drive a b</text>"), std::string::npos);  // not "to b": nothing says b is where it goes
  EXPECT_EQ(count(svg, ">300</text>"), 2U);                      // 25 rows: the axis above and below
}

}  // namespace
}  // namespace dartplan::testing
