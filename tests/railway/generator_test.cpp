// The railway generator: deterministic by seed, the paper's counts, solvable by construction
// (checked by solving small instances with validated plans), infeasible where asked.

#include <gtest/gtest.h>

#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "dartplan/ground/grounder.hpp"
#include "dartplan/ground/simplifier.hpp"
#include "dartplan/railway/generator.hpp"
#include "dartplan/railway/pddl_writer.hpp"
#include "dartplan/railway/random.hpp"
#include "dartplan/solve/plan_validation.hpp"
#include "dartplan/solve/planner.hpp"
#include "dartplan/solve/sequential_search.hpp"
#include "support/pddl_fixtures.hpp"

namespace dartplan::testing {
namespace {

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const char c : text) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  return h;
}

solve::SolveResult solve_text(const std::string& problem_text, double seconds = 30) {
  const pddl::Domain domain = pddl::parse_domain_file(source_dir() + "/domains/railway/domain.pddl");
  const pddl::Problem problem = pddl::parse_problem_text(domain, problem_text);
  const ground::GroundTask task = ground::simplify(ground::ground(domain, problem));
  solve::SolveOptions options;
  options.time_limit_seconds = seconds;
  solve::SolveObserver quiet;
  solve::Planner planner(task, options, quiet, solve::validating_checker(domain, problem, task, options.epsilon));
  return planner.solve();
}

TEST(Random, IsTheSameSequenceEverywhere) {
  // xoshiro256** seeded by splitmix64: pinned, so that any change of the generator is noticed.
  railway::Random rng(1);
  EXPECT_EQ(rng.next(), 12966619160104079557ULL);
  EXPECT_EQ(rng.next(), 9600361134598540522ULL);
  EXPECT_EQ(railway::Random(42).between(150, 350), 321);
  railway::Random sampler(42);
  for (int i = 0; i < 1000; ++i) {
    const std::int64_t x = sampler.between(150, 350);
    ASSERT_GE(x, 150);
    ASSERT_LE(x, 350);
  }
  // Two generators of one seed agree draw for draw; another seed does not.
  railway::Random a(7), b(7), c(8);
  std::size_t differ = 0;
  for (int i = 0; i < 100; ++i) {
    const std::int64_t x = a.between(0, 1'000'000);
    ASSERT_EQ(x, b.between(0, 1'000'000)) << "draw " << i;
    differ += x != c.between(0, 1'000'000) ? 1 : 0;
  }
  EXPECT_GT(differ, 90U);
}

TEST(Generator, TheSameSeedGivesTheSameInstance) {
  const railway::NominalParams params{4, 6, 40, 3, 11};
  const std::string a = railway::write_problem(railway::generate_nominal(params));
  EXPECT_EQ(a, railway::write_problem(railway::generate_nominal(params)));
  railway::NominalParams other = params;
  other.seed = 12;
  EXPECT_NE(a, railway::write_problem(railway::generate_nominal(other)));
  // Pinned: the text for this seed must not change across platforms or by accident (a
  // deliberate change of the generator updates this number).
  EXPECT_EQ(fnv1a(a), 8806803435093174575ULL) << "hash " << fnv1a(a);
}

TEST(Generator, WritesTheCountsItWasAskedFor) {
  railway::Instance instance = railway::generate_nominal({5, 7, 60, 4, 3});
  railway::add_disruptions(instance, {1, 2, 3, 1}, 9);
  const railway::InstanceStats s = railway::instance_stats(instance);
  EXPECT_EQ(s.trains, 5U);
  EXPECT_EQ(s.stations, 7U);
  EXPECT_EQ(s.points, 61U);  // one depot for the rescue engine
  EXPECT_EQ(s.junctions, 4U);
  EXPECT_EQ(s.blocked_trains, 1U);
  EXPECT_EQ(s.blocked_tracks, 2U);
  EXPECT_EQ(s.slowdowns, 3U);
  EXPECT_EQ(s.engine_failures, 1U);
  EXPECT_EQ(s.engines, 1U);
  EXPECT_EQ(railway::feasibility_problem(instance), "");
  // The written problem parses against the domain and names every object.
  const pddl::Domain domain = pddl::parse_domain_file(source_dir() + "/domains/railway/domain.pddl");
  const pddl::Problem problem = pddl::parse_problem_text(domain, railway::write_problem(instance));
  EXPECT_EQ(problem.objects.size(), 61U + 5U + 1U + 7U + 2U);
}

TEST(Generator, ThePaperSuiteHasItsTablesCounts) {
  const std::vector<railway::SuiteEntry> suite = railway::paper_suite(1);
  ASSERT_EQ(suite.size(), 200U);
  EXPECT_EQ(suite[0].name, "p1");
  EXPECT_EQ(suite[0].group, "S1");
  EXPECT_EQ(suite[0].nominal.trains, 3U);
  EXPECT_EQ(suite[0].nominal.points, 50U);
  EXPECT_EQ(suite[99].group, "VL3");
  EXPECT_EQ(suite[99].nominal.trains, 120U);
  EXPECT_EQ(suite[99].nominal.stations, 150U);
  EXPECT_EQ(suite[99].nominal.points, 1000U);
  EXPECT_EQ(suite[99].nominal.junctions, 100U);
  EXPECT_TRUE(suite[100].disrupted);
  EXPECT_EQ(suite[100].nominal.seed, suite[0].nominal.seed);  // p101 is p1 disrupted
  EXPECT_EQ(suite[100].nominal.points, 50U);  // 51 with the rescue engine's depot
  EXPECT_EQ(suite[199].disruptions.blocked_trains, 10U);
  EXPECT_EQ(suite[199].disruptions.blocked_tracks, 42U);
  EXPECT_EQ(suite[199].disruptions.engine_failures, 8U);
  EXPECT_EQ(suite[199].disruptions.slowdowns, 63U);
  // The small groups generate and pass their own check.
  for (const railway::SuiteEntry& e : suite) {
    if (e.group != "S1") continue;
    railway::Instance instance = railway::generate_nominal(e.nominal);
    if (e.disrupted) railway::add_disruptions(instance, e.disruptions, e.nominal.seed + 500);
    EXPECT_EQ(railway::feasibility_problem(instance), "") << e.name;
  }
}

// Every fact `(name a b ...)` of the written problem, as "name a b ...".
std::set<std::string> facts(const std::string& text, const std::string& name) {
  std::set<std::string> out;
  const std::regex fact("\\((" + name + ") ([^()]*)\\)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), fact); it != std::sregex_iterator(); ++it) {
    out.insert((*it)[1].str() + " " + (*it)[2].str());
  }
  return out;
}

std::string swap_first_two(const std::string& fact) {
  std::istringstream in(fact);
  std::string name, a, b, rest;
  in >> name >> a >> b;
  std::getline(in, rest);
  return name + " " + b + " " + a + rest;
}

std::string goal_of(const std::string& text) { return text.substr(text.find("(:goal")); }

// Invariants over many seeds: the network is symmetric (routing, accessibility, gauges,
// distances, slowdowns, blockages), every route and rescue exists, disruptions keep the goal.
TEST(Generator, InvariantsHoldOnManySeeds) {
  for (std::uint64_t seed = 1; seed <= 25; ++seed) {
    railway::Instance nominal = railway::generate_nominal({4, 6, 45, 3, seed});
    railway::Instance disrupted = nominal;
    railway::add_disruptions(disrupted, {1, 2, 2, 1}, seed + 100);
    railway::Instance route = railway::generate_route({3, 4, 2, 1, seed});
    railway::add_disruptions(route, {1, 1, 1, 1}, seed + 200);
    for (const railway::Instance* instance : {&nominal, &disrupted, &route}) {
      EXPECT_EQ(railway::feasibility_problem(*instance), "") << instance->name;
      const std::string text = railway::write_problem(*instance);
      for (const char* name : {"connected", "not-connected", "track-accessible", "track-clear", "track-blocked"}) {
        const std::set<std::string> all = facts(text, name);
        for (const std::string& f : all) EXPECT_EQ(all.count(swap_first_two(f)), 1U) << instance->name << ": " << f;
      }
      EXPECT_GE(facts(text, "connected").size(), 2 * instance->segments.size() - 2 * instance->junctions.size());
      const std::set<std::string> gauges = facts(text, "track-gauge");
      for (const std::string& f : gauges) EXPECT_EQ(gauges.count(swap_first_two(f)), 1U) << instance->name << ": " << f;
      for (const char* function : {"distance", "slowdown", "track-clear-time"}) {
        const std::regex value("\\(= \\(" + std::string(function) + " ([^ ]+) ([^ )]+)\\) ([^)]+)\\)");
        std::map<std::pair<std::string, std::string>, std::string> values;
        for (auto it = std::sregex_iterator(text.begin(), text.end(), value); it != std::sregex_iterator(); ++it) {
          values[{(*it)[1].str(), (*it)[2].str()}] = (*it)[3].str();
        }
        for (const auto& [ends, v] : values) {
          const std::string reverse = values[std::make_pair(ends.second, ends.first)];
          EXPECT_EQ(reverse, v) << instance->name << ": " << function << " " << ends.first;
        }
      }
    }
    EXPECT_EQ(goal_of(railway::write_problem(nominal)), goal_of(railway::write_problem(disrupted))) << seed;
    const railway::InstanceStats s = railway::instance_stats(disrupted);
    EXPECT_EQ(s.blocked_trains + s.blocked_tracks + s.slowdowns + s.engine_failures, 6U) << seed;
  }
}

// Solvable by construction: small instances of every kind get plans (from the sequential
// search, no time limit, so the test does not depend on the machine's speed), validated.
TEST(Generator, SmallInstancesOfEveryKindSolve) {
  railway::Instance nominal = railway::generate_nominal({2, 3, 14, 2, 5});
  railway::Instance disrupted = railway::generate_nominal({2, 3, 14, 2, 6});
  railway::add_disruptions(disrupted, {1, 1, 1, 1}, 7);
  railway::Instance route = railway::generate_route({2, 2, 1, 0, 8});
  const pddl::Domain domain = pddl::parse_domain_file(source_dir() + "/domains/railway/domain.pddl");
  for (const railway::Instance* instance : {&nominal, &disrupted, &route}) {
    const pddl::Problem problem = pddl::parse_problem_text(domain, railway::write_problem(*instance));
    const ground::GroundTask task = ground::simplify(ground::ground(domain, problem));
    const auto actions = solve::find_sequential_plan(task, {1e9, 5'000'000, nullptr});
    ASSERT_TRUE(actions.has_value()) << instance->name;
    const solve::TimedPlan plan = solve::earliest_schedule(task, *actions, 1);
    EXPECT_EQ(solve::validating_checker(domain, problem, task, Rational(1, 1000))(plan), "") << instance->name;
  }
}

// Twenty trains from both ends of a line of six passing loops: greedy search on all goals at
// once gets lost among the trains (here: beyond its state limit), train after train it gets
// through, in an order that lets trains follow each other. Limited by states, not seconds, so
// the outcome does not depend on the machine.
TEST(Generator, ManyTrainsOnARouteGetAPlanTrainAfterTrain) {
  const railway::Instance route = railway::generate_route({6, 20, 2, 1, 1});
  const pddl::Domain domain = pddl::parse_domain_file(source_dir() + "/domains/railway/domain.pddl");
  const pddl::Problem problem = pddl::parse_problem_text(domain, railway::write_problem(route));
  const ground::GroundTask task = ground::simplify(ground::ground(domain, problem));
  const auto actions = solve::find_sequential_plan(task, {1e9, 20'000, nullptr});
  ASSERT_TRUE(actions.has_value());
  const solve::TimedPlan plan = solve::earliest_schedule(task, *actions, 1);
  EXPECT_EQ(solve::validating_checker(domain, problem, task, Rational(1, 1000))(plan), "");
  // Trains heading the same way follow each other: far shorter than one train after another
  // in the goal's order (7148 min).
  EXPECT_LT(plan.makespan, 2'000'000) << units_text(plan.makespan);
}

// The head-on twin on 6 loops with 6 trains: t1 cannot reach its goal before t2 has passed it
// (t1's own loop is the only one broad trains can pass at). t1's goal group, first in the
// goal's order, fails within its share of the work and goes after the others; t2 gets through
// only because its search does not stop where helpful actions run out (t1 stepping aside is
// none). Without either, no plan (checked by removing each).
TEST(Generator, AFeasibleTwinGetsAPlanWhenTheTrainInTheWayGoesFirst) {
  railway::Instance route = railway::generate_route({6, 6, 1, 1, 1});
  railway::make_head_on(route, true);
  const pddl::Domain domain = pddl::parse_domain_file(source_dir() + "/domains/railway/domain.pddl");
  const pddl::Problem problem = pddl::parse_problem_text(domain, railway::write_problem(route));
  const ground::GroundTask task = ground::simplify(ground::ground(domain, problem));
  const auto actions = solve::find_sequential_plan(task, {1e9, 2'000'000, nullptr, 40'000'000});
  ASSERT_TRUE(actions.has_value());
  const solve::TimedPlan plan = solve::earliest_schedule(task, *actions, 1);
  EXPECT_EQ(solve::validating_checker(domain, problem, task, Rational(1, 1000))(plan), "");
}

TEST(Generator, InfeasibleInstancesAreProvenUnsolvable) {
  for (const railway::Infeasibility how : {railway::Infeasibility::kCutRoute, railway::Infeasibility::kWrongGaugeRescue}) {
    railway::Instance instance = railway::generate_nominal({3, 4, 30, 2, 2});
    railway::make_infeasible(instance, how, 3);
    EXPECT_NE(railway::feasibility_problem(instance), "");
    const solve::SolveResult r = solve_text(railway::write_problem(instance));
    EXPECT_EQ(r.outcome, solve::Outcome::kUnsolvable) << r.reason;
  }
}

TEST(Generator, RefusesCountsThatDoNotFit) {
  EXPECT_THROW((void)railway::generate_nominal({10, 5, 20, 2, 1}), std::invalid_argument);
  EXPECT_THROW((void)railway::generate_route({2, 2, 3, 1, 1}), std::invalid_argument);
  railway::Instance instance = railway::generate_nominal({2, 3, 14, 2, 5});
  EXPECT_THROW(railway::add_disruptions(instance, {2, 0, 0, 1}, 1), std::invalid_argument);
}

TEST(PddlWriter, WritesFixedPointQuantitiesExactly) {
  EXPECT_EQ(railway::fixed_text(250, 1), "25");
  EXPECT_EQ(railway::fixed_text(1125, 3), "1.125");
  EXPECT_EQ(railway::fixed_text(1100, 3), "1.1");
  EXPECT_EQ(railway::fixed_text(5, 3), "0.005");
  EXPECT_EQ(railway::fixed_text(-15, 1), "-1.5");
}

}  // namespace
}  // namespace dartplan::testing
