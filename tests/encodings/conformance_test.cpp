// What every registered encoding must do, whatever it is: find the optimal makespan of small
// temporal fixtures (validated as printed), agree with the others on random job shops, turn every
// model of hundreds of random temporal tasks into a valid plan, refuse by
// name every construct it does not declare, solve the ones it declares, and, where it declares
// warm starts, make a given plan its model. The suites iterate the registry, so a new encoding
// (a folder under encodings/) is tested here without any edit.

#include <gtest/gtest.h>

#include <iostream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "dartplan/encodings/registry.hpp"
#include "dartplan/ground/task_features.hpp"
#include "dartplan/solve/sequential_search.hpp"
#include "support/pddl_fixtures.hpp"
#include "support/random_routes.hpp"
#include "support/solving.hpp"
#include "support/temporal_fixtures.hpp"

namespace dartplan::testing {
namespace {

std::unique_ptr<Solved> solve_with(const std::string& domain, const std::string& problem, const std::string& encoding) {
  solve::SolveOptions options;
  options.encoding = encoding;
  options.time_limit_seconds = 60;
  options.search_first = false;  // the search would answer the easy ones before any formula
  return solve_problem(pddl::parse_domain_text(domain), problem, "", options);
}

// A construct of task_features.hpp, in a fixture that needs it: each encoding either declares
// it and solves the fixture, or refuses it by name.
struct FeatureFixture {
  ground::TaskFeature feature;
  const char* domain;
  const char* problem;
};

const std::vector<FeatureFixture>& feature_fixtures() {
  static const std::vector<FeatureFixture> kFixtures{
      {ground::TaskFeature::kDurationInequalities, R"((define (domain soak) (:requirements :durative-actions :duration-inequalities)
  (:predicates (wet))
  (:durative-action soak :parameters () :duration (and (>= ?duration 2) (<= ?duration 5)) :condition ()
    :effect (at end (wet)))))",
       "(define (problem p) (:domain soak) (:init) (:goal (wet)))"},
      // Mending needs light, which only holds while the match burns.
      {ground::TaskFeature::kRequiredConcurrency, R"((define (domain fuse) (:requirements :durative-actions)
  (:predicates (unused) (light) (mended))
  (:durative-action strike :parameters () :duration (= ?duration 5) :condition (at start (unused))
    :effect (and (at start (not (unused))) (at start (light)) (at end (not (light)))))
  (:durative-action mend :parameters () :duration (= ?duration 2) :condition (over all (light))
    :effect (at end (mended)))))",
       "(define (problem p) (:domain fuse) (:init (unused)) (:goal (mended)))"},
      {ground::TaskFeature::kTimedInitialLiterals, R"((define (domain window) (:requirements :durative-actions :timed-initial-literals)
  (:predicates (open) (shipped))
  (:durative-action ship :parameters () :duration (= ?duration 3) :condition (over all (open)) :effect (at end (shipped)))))",
       "(define (problem p) (:domain window) (:init (at 10 (open)) (at 20 (not (open)))) (:goal (shipped)))"},
      {ground::TaskFeature::kNumericFluents, R"((define (domain tank) (:requirements :durative-actions :numeric-fluents)
  (:predicates (full))
  (:functions (level))
  (:durative-action fill :parameters () :duration (= ?duration 2) :condition (at start (< (level) 10))
    :effect (at end (increase (level) 5)))
  (:action seal :parameters () :precondition (>= (level) 10) :effect (full))))",
       "(define (problem p) (:domain tank) (:init (= (level) 0)) (:goal (full)))"},
      // Ringing twice gives `full`: the second ring's end finds `half` from the first.
      {ground::TaskFeature::kConditionalEffects, R"((define (domain bell) (:requirements :durative-actions :conditional-effects)
  (:predicates (half) (full))
  (:durative-action ring :parameters () :duration (= ?duration 10) :condition ()
    :effect (and (at end (half)) (when (at end (half)) (at end (full)))))))",
       "(define (problem p) (:domain bell) (:init) (:goal (full)))"},
      {ground::TaskFeature::kConditionalOverAll, R"((define (domain lamp) (:requirements :durative-actions :conditional-effects)
  (:predicates (power) (lit) (flag))
  (:durative-action glow :parameters () :duration (= ?duration 4) :condition ()
    :effect (and (at end (flag)) (when (over all (power)) (at end (lit)))))
  (:durative-action switch :parameters () :duration (= ?duration 1) :condition () :effect (at end (power)))))",
       "(define (problem p) (:domain lamp) (:init) (:goal (lit)))"},
      // Filling lasts as long as the level is short of 10 when it starts.
      {ground::TaskFeature::kStateDurations, R"((define (domain top-up) (:requirements :durative-actions :numeric-fluents)
  (:predicates (full))
  (:functions (level))
  (:durative-action fill :parameters () :duration (= ?duration (- 10 (level))) :condition (at start (< (level) 10))
    :effect (and (at end (assign (level) 10)) (at end (full))))))",
       "(define (problem p) (:domain top-up) (:init (= (level) 4)) (:goal (full)))"},
  };
  return kFixtures;
}

std::vector<std::string> names() { return encodings::encoding_names(); }

std::string test_name(std::string name) {
  for (char& c : name) c = (std::isalnum(static_cast<unsigned char>(c)) != 0) ? c : '_';
  return name;
}

class EncodingFixtures : public ::testing::TestWithParam<std::tuple<std::string, Fixture>> {};

TEST_P(EncodingFixtures, FindTheOptimalMakespan) {
  const auto& [encoding, fixture] = GetParam();
  const auto s = solve_with(fixture.domain, fixture.problem, encoding);
  ASSERT_EQ(s->result.outcome, solve::Outcome::kPlan) << s->result.reason << "\n" << s->text;
  EXPECT_LE(*s->result.lower_bound, s->result.plan.makespan);
  EXPECT_EQ(units_text(s->result.plan.makespan), fixture.makespan) << s->text;
  EXPECT_EQ(s->result.status,
            fixture.optimal_by_bound ? solve::MakespanStatus::kOptimal : solve::MakespanStatus::kOptimalForHorizon)
      << s->result.reason;
}

INSTANTIATE_TEST_SUITE_P(Conformance, EncodingFixtures, ::testing::Combine(::testing::ValuesIn(names()), ::testing::ValuesIn(temporal_fixtures())),
                         [](const auto& param) {
                           return test_name(std::get<0>(param.param) + "_" + std::get<1>(param.param).name);
                         });

class EncodingFeatures : public ::testing::TestWithParam<std::tuple<std::string, FeatureFixture>> {};

TEST_P(EncodingFeatures, SolveWhatTheyDeclareAndRefuseTheRestByName) {
  const auto& [encoding, fixture] = GetParam();
  const encodings::EncodingInfo& info = *encodings::find_encoding(encoding);
  // The fixture really has the construct (else the refusal below would test nothing).
  const pddl::Domain domain = pddl::parse_domain_text(fixture.domain);
  const pddl::Problem problem = pddl::parse_problem_text(domain, fixture.problem);
  const std::vector<ground::FeatureUse> uses = ground::task_features(ground::simplify(ground::ground(domain, problem)));
  const auto use = std::find_if(uses.begin(), uses.end(), [&](const ground::FeatureUse& u) { return u.feature == fixture.feature; });
  ASSERT_NE(use, uses.end());
  // It says where, as file:line:col ("(ring), domain.pddl:3:40").
  EXPECT_NE(use->where.find(".pddl:"), std::string::npos) << use->where;
  if (info.supports(fixture.feature)) {
    const auto s = solve_with(fixture.domain, fixture.problem, encoding);
    EXPECT_EQ(s->result.outcome, solve::Outcome::kPlan) << s->result.reason;  // validated as printed
    return;
  }
  try {
    (void)solve_with(fixture.domain, fixture.problem, encoding);
    ADD_FAILURE() << encoding << " took " << ground::to_string(fixture.feature) << " without declaring it";
  } catch (const encodings::UnsupportedTask& e) {
    EXPECT_NE(std::string(e.what()).find(ground::to_string(fixture.feature)), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(encoding), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(use->where), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Conformance, EncodingFeatures,
                         ::testing::Combine(::testing::ValuesIn(names()), ::testing::ValuesIn(feature_fixtures())),
                         [](const auto& param) {
                           return test_name(std::get<0>(param.param) + "_" + ground::to_string(std::get<1>(param.param).feature));
                         });

class EveryEncoding : public ::testing::TestWithParam<std::string> {};

// Random job-shop-like instances: jobs of random durations on a few machines, some jobs needing
// another job done first. Every encoding must find valid plans of the parallel encoding's
// optimal makespan.
TEST_P(EveryEncoding, AgreesWithTheParallelEncodingOnRandomJobShops) {
  const char* domain = R"((define (domain shop) (:requirements :typing :durative-actions :numeric-fluents)
  (:types job machine)
  (:predicates (free ?m - machine) (todo ?j - job) (done ?j - job) (after ?j ?k - job) (ready ?j - job))
  (:functions (length ?j - job))
  (:durative-action run :parameters (?j - job ?m - machine) :duration (= ?duration (length ?j))
    :condition (and (at start (free ?m)) (at start (todo ?j)) (at start (ready ?j)))
    :effect (and (at start (not (free ?m))) (at start (not (todo ?j))) (at end (free ?m)) (at end (done ?j))))
  (:durative-action release :parameters (?j ?k - job) :duration (= ?duration 1)
    :condition (and (at start (after ?k ?j)) (at start (done ?j)))
    :effect (at end (ready ?k)))))";
  std::mt19937 rng(7);
  for (int round = 0; round < 6; ++round) {
    const int jobs = 2 + static_cast<int>(rng() % 3);
    const int machines = 1 + static_cast<int>(rng() % 2);
    std::string objects, init, goal;
    for (int j = 0; j < jobs; ++j) {
      const std::string name = "j" + std::to_string(j);
      objects += " " + name;
      init += " (todo " + name + ") (= (length " + name + ") " + std::to_string(1 + rng() % 5) + "." +
              std::to_string(rng() % 10) + ")";
      init += j > 0 && rng() % 2 == 0 ? " (after " + name + " j" + std::to_string(j - 1) + ")" : " (ready " + name + ")";
      goal += " (done " + name + ")";
    }
    objects += " - job";
    for (int m = 0; m < machines; ++m) {
      objects += " m" + std::to_string(m);
      init += " (free m" + std::to_string(m) + ")";
    }
    const std::string problem = "(define (problem r) (:domain shop) (:objects" + objects + " - machine) (:init" + init +
                                ") (:goal (and" + goal + ")))";
    const auto parallel = solve_with(domain, problem, "parallel");
    const auto s = solve_with(domain, problem, GetParam());
    ASSERT_EQ(parallel->result.outcome, solve::Outcome::kPlan) << problem << "\n" << parallel->result.reason;
    ASSERT_EQ(s->result.outcome, solve::Outcome::kPlan) << problem << "\n" << s->result.reason;
    EXPECT_EQ(parallel->result.plan.makespan, s->result.plan.makespan)
        << problem << "\nparallel:\n" << parallel->text << GetParam() << ":\n" << s->text;
  }
}

// Two broad-gauge trains facing each other through two loops whose sidings are meter gauge only,
// each train's goal beyond the other (tests/fixtures/solve/no-pass-2-2.pddl): no plan exists.
// No encoding may answer sat at any horizon it reaches (the parallel encoding once did, on a
// twin of this, and the model then failed to decode or validate).
TEST_P(EveryEncoding, NeverClaimsAPlanWhereTrainsCannotPass) {
  solve::SolveOptions options;
  options.encoding = GetParam();
  options.time_limit_seconds = 60;
  options.search_first = false;
  options.projection_proofs = false;  // it would prove no plan at once; this is about the encodings
  // Every horizon up to these is checked, unsat (the step encodings start at 14, the relaxed
  // layer of the goal; a causal step is one more copy of every action, and the second costs 10 s).
  options.max_horizon = GetParam() == "causal" ? 1 : 20;
  const auto s = solve_problem(pddl::parse_domain_file(source_dir() + "/domains/railway/domain.pddl"), "",
                               source_dir() + "/tests/fixtures/solve/no-pass-2-2.pddl", options);
  EXPECT_EQ(s->result.outcome, solve::Outcome::kNoPlan) << s->result.reason << "\n" << s->text;
  EXPECT_EQ(s->result.stop, solve::StopReason::kHorizonLimit) << s->result.reason;
}

// A warm start makes the given plan the model: the plan the solver reports is the given one. An
// encoding that declares none says so when asked.
TEST_P(EveryEncoding, TakesAPlanAsItsModelWhereItDeclaresWarmStarts) {
  const encodings::EncodingInfo& info = *encodings::find_encoding(GetParam());
  const Fixture& chain = temporal_fixture("chain");
  const pddl::Domain domain = pddl::parse_domain_text(chain.domain);
  const pddl::Problem problem = pddl::parse_problem_text(domain, chain.problem);
  const ground::GroundTask task = ground::simplify(ground::ground(domain, problem));
  const auto actions = solve::find_sequential_plan(task, {});
  ASSERT_TRUE(actions);
  // Later than the earliest schedule: the model must keep the given times, not the best ones.
  solve::TimedPlan plan = solve::earliest_schedule(task, *actions, 1);
  for (solve::TimedStep& step : plan.steps) step.start += 500;
  z3::context context;
  z3::solver solver(context);
  const auto encoding = encodings::make_encoding(GetParam(), task, context, solver, {});
  std::vector<encodings::PlannedAction> planned;
  for (const solve::TimedStep& step : plan.steps) planned.push_back({step.action, step.start, step.duration});
  if (!info.capabilities.warm_start) {
    EXPECT_THROW((void)encoding->plan_literals(planned), std::logic_error);
    return;
  }
  const z3::expr_vector literals = encoding->plan_literals(planned);
  z3::expr_vector assumptions = literals;
  assumptions.push_back(encoding->horizon_literal());
  ASSERT_EQ(solver.check(assumptions), z3::sat);
  std::vector<std::int64_t> starts;
  for (const encodings::ScheduledHappening& h : encoding->schedule(solver.get_model())) {
    if (task.happening(h.happening).kind != ground::Happening::Kind::kEnd) starts.push_back(h.time);
  }
  std::vector<std::int64_t> expected;
  for (const solve::TimedStep& step : plan.steps) expected.push_back(step.start);
  std::sort(starts.begin(), starts.end());
  EXPECT_EQ(starts, expected);
}

// What the planner reads before encoding (whether a horizon is worth starting): the predicted
// formula is the encoded one within a factor of two, on random routes through passing loops, at
// the horizon the encoding would start with for a goal ten layers away.
TEST_P(EveryEncoding, PredictsTheSizeOfAHorizonWithinAFactorOfTwo) {
  const pddl::Domain railway = pddl::parse_domain_file(source_dir() + "/domains/railway/domain.pddl");
  for (const std::uint64_t seed : {4, 7}) {
    const pddl::Problem problem = pddl::parse_problem_text(railway, random_route_problem(seed));
    const ground::GroundTask task = ground::simplify(ground::ground(railway, problem));
    z3::context context;
    z3::solver solver(context);
    const auto encoding = encodings::make_encoding(GetParam(), task, context, solver, {});
    const std::size_t horizon = encoding->first_horizon(10);
    const double predicted = encoding->predicted_cost(horizon).assertions;
    while (encoding->steps() < horizon) encoding->add_step();
    (void)encoding->horizon_literal();
    const double actual = static_cast<double>(encoding->size().assertions);
    EXPECT_GT(predicted, actual / 2) << "seed " << seed;
    EXPECT_LT(predicted, actual * 2) << "seed " << seed;
    EXPECT_GT(encoding->predicted_cost(horizon).seconds, 0.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Conformance, EveryEncoding, ::testing::ValuesIn(names()),
                         [](const auto& param) { return test_name(param.param); });

}  // namespace
}  // namespace dartplan::testing

namespace dartplan::testing {
namespace {

// Where an encoding declares fixed executions: the executions given are in every model as they
// are, and the free actions fit around them (one machine: a job fixed from 1.0 to 4.0 leaves the
// other no room before it, so it runs after: 7.001).
class FixedExecutions : public ::testing::TestWithParam<std::string> {};

TEST_P(FixedExecutions, HoldsThemAndFitsTheRestAround) {
  const encodings::EncodingInfo& info = *encodings::find_encoding(GetParam());
  const Fixture& shop = temporal_fixture("shared_resource");
  const pddl::Domain domain = pddl::parse_domain_text(shop.domain);
  const pddl::Problem problem = pddl::parse_problem_text(domain, shop.problem);
  const ground::GroundTask task = ground::simplify(ground::ground(domain, problem));
  std::optional<ground::ActionId> first, second;
  for (const ground::ActionId a : task.actions.ids()) {
    const std::string name = ground::action_name(task, task.action(a));
    if (name == "(run j1)") first = a;
    if (name == "(run j2)") second = a;
  }
  ASSERT_TRUE(first && second);
  encodings::EncodingOptions options;
  options.fixed = {{*first, 1000, 3000}};
  options.free_actions.assign(task.actions.size(), false);
  options.free_actions[*second] = true;
  z3::context context;
  z3::solver solver(context);
  if (!info.capabilities.fixed_executions) {
    EXPECT_THROW((void)encodings::make_encoding(GetParam(), task, context, solver, options), std::invalid_argument);
    return;
  }
  const auto encoding = encodings::make_encoding(GetParam(), task, context, solver, options);
  encoding->add_step();
  const z3::expr horizon = encoding->horizon_literal();
  auto at_most = [&](std::int64_t units) {
    const z3::expr guard = context.bool_const(("at_most_" + std::to_string(units)).c_str());
    solver.add(z3::implies(guard, encoding->makespan() <= context.int_val(units)));
    z3::expr_vector assumptions(context);
    assumptions.push_back(horizon);
    assumptions.push_back(guard);
    return solver.check(assumptions);
  };
  EXPECT_EQ(at_most(7000), z3::unsat) << "the free job cannot go before the fixed one";
  ASSERT_EQ(at_most(7001), z3::sat);
  std::vector<std::pair<std::int64_t, std::string>> starts;
  for (const encodings::ScheduledHappening& h : encoding->schedule(solver.get_model())) {
    if (task.happening(h.happening).kind == ground::Happening::Kind::kStart) {
      starts.emplace_back(h.time, ground::action_name(task, task.action(task.happening(h.happening).action)));
    }
  }
  std::sort(starts.begin(), starts.end());
  const std::vector<std::pair<std::int64_t, std::string>> expected{{1000, "(run j1)"}, {4001, "(run j2)"}};
  EXPECT_EQ(starts, expected);
}

// A fixed execution's conditional effects fire as the state decides, not as constants: two
// fixed presses of a toggle switch the lamp on at 1 and off again at 4, and a free look of
// `length` that needs it on throughout fits between them only if it lasts at most 3 - 2ε.
TEST_P(FixedExecutions, DecideWhichConditionalEffectsOfTheFixedPartFire) {
  const encodings::EncodingInfo& info = *encodings::find_encoding(GetParam());
  if (!info.capabilities.fixed_executions || !info.supports(ground::TaskFeature::kConditionalEffects)) GTEST_SKIP();
  for (const auto& [length, fits] : {std::pair{"2.997", true}, std::pair{"2.999", false}}) {
    const pddl::Domain domain = pddl::parse_domain_text(std::string(R"((define (domain lamp)
  (:requirements :durative-actions :conditional-effects)
  (:predicates (on) (off) (seen))
  (:durative-action press :parameters () :duration (= ?duration 1) :condition ()
    :effect (and (when (at start (off)) (at end (and (on) (not (off)))))
                 (when (at start (on)) (at end (and (off) (not (on)))))))
  (:durative-action look :parameters () :duration (= ?duration )") + length + R"()
    :condition (and (at start (on)) (over all (on))) :effect (at end (seen)))))");
    const pddl::Problem problem = pddl::parse_problem_text(domain, "(define (problem p) (:domain lamp) (:init (off)) (:goal (seen)))");
    const ground::GroundTask task = ground::simplify(ground::ground(domain, problem));
    std::optional<ground::ActionId> press, look;
    for (const ground::ActionId a : task.actions.ids()) {
      (ground::action_name(task, task.action(a)) == "(press)" ? press : look) = a;
    }
    ASSERT_TRUE(press && look);
    encodings::EncodingOptions options;
    options.fixed = {{*press, 0, 1000}, {*press, 3000, 1000}};
    options.free_actions.assign(task.actions.size(), false);
    options.free_actions[*look] = true;
    z3::context context;
    z3::solver solver(context);
    const auto encoding = encodings::make_encoding(GetParam(), task, context, solver, options);
    encoding->add_step();
    z3::expr_vector assumptions(context);
    assumptions.push_back(encoding->horizon_literal());
    const z3::check_result r = solver.check(assumptions);
    ASSERT_EQ(r, fits ? z3::sat : z3::unsat) << length;
    if (!fits) continue;
    for (const encodings::ScheduledHappening& h : encoding->schedule(solver.get_model())) {
      if (task.happening(h.happening).action != *look || task.happening(h.happening).kind != ground::Happening::Kind::kStart) continue;
      EXPECT_GE(h.time, 1001);  // after the lamp is on
      EXPECT_LE(h.time, 1002);  // and ending an ε before it goes off at 4
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Conformance, FixedExecutions, ::testing::ValuesIn(names()),
                         [](const auto& param) { return test_name(param.param); });

}  // namespace
}  // namespace dartplan::testing

namespace dartplan::testing {
namespace {

// A random small temporal task: 0-ary atoms, durative actions with random conditions at start,
// over all and at end (positive or negative) and random effects at either end; a random initial
// state and a goal of one or two atoms it lacks. It may also have timed initial literals (one
// to three, at random times) and conditional effects (most actions one or two, on conditions at
// start and at end). Written as PDDL, so the front end, the grounder and the
// validator see it as a user's file.
struct RandomTask {
  std::string domain;
  std::string problem;
};

struct RandomFeatures {
  bool timed_literals = false;
  bool conditional_effects = false;
};

RandomTask random_task(std::mt19937& rng, RandomFeatures features = {}) {
  const bool timed_literals = features.timed_literals;
  const int atoms = 3 + static_cast<int>(rng() % 4);
  const int actions = 2 + static_cast<int>(rng() % 4);
  auto atom = [&] { return "(a" + std::to_string(rng() % atoms) + ")"; };
  auto literal = [&] { return rng() % 4 == 0 ? "(not " + atom() + ")" : atom(); };
  std::string init;
  std::vector<std::string> absent;
  for (int a = 0; a < atoms; ++a) {
    const std::string name = "(a" + std::to_string(a) + ")";
    if (a > 0 && rng() % 2 == 0) {
      init += " " + name;
    } else {
      absent.push_back(name);
    }
  }
  // The goal is something the first action gives, so that most tasks have a plan.
  const std::string wanted = absent[rng() % absent.size()];
  RandomTask task;
  task.domain = std::string("(define (domain random) (:requirements :durative-actions :negative-preconditions") +
                (timed_literals ? " :timed-initial-literals" : "") +
                (features.conditional_effects ? " :conditional-effects" : "") + ") (:predicates";
  for (int a = 0; a < atoms; ++a) task.domain += " (a" + std::to_string(a) + ")";
  task.domain += ")";
  for (int d = 0; d < actions; ++d) {
    std::string conditions;
    for (const char* when : {"at start", "over all", "at end"}) {
      if (rng() % (when[3] == 's' ? 2 : 3) == 0) conditions += std::string(" (") + when + " " + literal() + ")";
    }
    std::string effects;
    for (const char* when : {"at start", "at end"}) {
      std::vector<std::string> written{d == 0 && when[3] == 'e' ? wanted : ""};  // at most once per end
      if (!written.front().empty()) effects += " (at end " + wanted + ")";
      for (auto k = rng() % 3; k > 0; --k) {
        const std::string a = atom();
        if (std::find(written.begin(), written.end(), a) != written.end()) continue;
        written.push_back(a);
        effects += std::string(" (") + when + " " + (rng() % 3 == 0 ? "(not " + a + ")" : a) + ")";
      }
    }
    if (effects.empty()) effects = " (at end " + atom() + ")";
    for (auto k = features.conditional_effects ? rng() % 3 : 0; k > 0; --k) {
      const std::string effect = rng() % 3 == 0 ? "(not " + atom() + ")" : atom();
      if (rng() % 3 == 0) {
        effects += " (when (at start " + literal() + ") (at start " + effect + "))";
      } else {
        const std::string at_start = rng() % 2 == 0 ? " (at start " + literal() + ")" : "";
        effects += " (when (and" + at_start + " (at end " + literal() + ")) (at end " + effect + "))";
      }
    }
    task.domain += " (:durative-action d" + std::to_string(d) + " :parameters () :duration (= ?duration " +
                   std::to_string(1 + rng() % 4) + (rng() % 2 == 0 ? ".5" : "") + ") :condition (and" + conditions +
                   ") :effect (and" + effects + "))";
  }
  task.domain += ")";
  const std::string goal = " " + wanted + (rng() % 2 == 0 ? " " + atom() : "");
  if (timed_literals) {
    for (auto k = 1 + rng() % 3; k > 0; --k) {
      init += " (at " + std::to_string(rng() % 9) + (rng() % 2 == 0 ? ".5" : "") + " " + literal() + ")";
    }
  }
  task.problem = "(define (problem r) (:domain random) (:init" + init + ") (:goal (and" + goal + ")))";
  return task;
}

// Every encoding on many random tasks: each plan it reports was validated as printed (a model
// that does not decode into a valid plan ends the run as a rejected plan, which is what this
// catches), no encoding calls a task unsolvable that another solves, and no plan is shorter
// than a makespan another encoding proved optimal.
// Solves `rounds` random tasks with every encoding that declares what they use; returns how
// many got a plan.
std::size_t solve_random_tasks(int rounds, RandomFeatures features) {
  std::mt19937 rng(2026);
  std::size_t planned = 0;
  std::map<std::string, std::size_t> outcomes;
  std::vector<std::string> encodings;
  for (const std::string& encoding : names()) {
    const encodings::EncodingInfo& info = *encodings::find_encoding(encoding);
    if ((!features.timed_literals || info.supports(ground::TaskFeature::kTimedInitialLiterals)) &&
        (!features.conditional_effects || info.supports(ground::TaskFeature::kConditionalEffects))) {
      encodings.push_back(encoding);
    }
  }
  for (int round = 0; round < rounds; ++round) {
    const RandomTask task = random_task(rng, features);
    std::optional<std::int64_t> proven;
    std::optional<std::int64_t> shortest;
    bool unsolvable = false;
    bool solved = false;
    for (const std::string& encoding : encodings) {
      solve::SolveOptions options;
      options.encoding = encoding;
      options.time_limit_seconds = 4;
      options.search_first = false;
      options.max_horizon = encoding == "causal" ? 3 : 12;
      const auto s = solve_problem(pddl::parse_domain_text(task.domain), task.problem, "", options);
      const solve::SolveResult& r = s->result;
      EXPECT_NE(r.outcome, solve::Outcome::kRejectedPlan) << encoding << ": " << r.reason << "\n" << task.domain << "\n" << task.problem;
      ++outcomes[encoding + " " + std::to_string(static_cast<int>(r.outcome)) + " " + solve::to_string(r.stop)];
      if (r.outcome == solve::Outcome::kUnsolvable) unsolvable = true;
      if (r.outcome != solve::Outcome::kPlan) continue;
      solved = true;
      shortest = std::min(shortest.value_or(r.plan.makespan), r.plan.makespan);
      if (r.status == solve::MakespanStatus::kOptimal) proven = r.plan.makespan;
    }
    EXPECT_FALSE(unsolvable && solved) << task.domain << "\n" << task.problem;
    if (proven) {
      EXPECT_EQ(*shortest, *proven) << task.domain << "\n" << task.problem;
    }
    planned += solved ? 1 : 0;
  }
  std::string counts;
  for (const auto& [what, n] : outcomes) counts += what + ": " + std::to_string(n) + "\n";
  std::cout << counts;
  return planned;
}

TEST(AllEncodings, EveryModelOfRandomTasksIsAValidPlan) {
  EXPECT_GE(solve_random_tasks(400, {}), 200U);  // the tasks are not all trivially unsolvable
}

// The same with timed literals, which every encoding that declares them places as fixed events.
TEST(AllEncodings, EveryModelOfRandomTasksWithTimedLiteralsIsAValidPlan) {
  EXPECT_GE(solve_random_tasks(200, {true, false}), 80U);
}

// A random small numeric task: two fluents (one sometimes undefined initially) and two atoms,
// durative actions with numeric conditions at start, at end or over all, increases, decreases (by
// constants or by ?duration) and assignments at either end, some with a duration read from a
// fluent; the goal an atom the first action gives, often with a numeric goal too.
RandomTask random_numeric_task(std::mt19937& rng) {
  auto fluent = [&] { return "(f" + std::to_string(rng() % 2) + ")"; };
  auto number = [&] { return std::to_string(1 + rng() % 4) + (rng() % 3 == 0 ? ".5" : ""); };
  static const char* const kComparisons[] = {">=", "<=", ">", "<"};
  RandomTask task;
  task.domain =
      "(define (domain numbers) (:requirements :durative-actions :numeric-fluents) (:predicates (a0) (a1)) (:functions (f0) (f1))";
  const int actions = 2 + static_cast<int>(rng() % 3);
  for (int d = 0; d < actions; ++d) {
    std::string conditions;
    for (auto k = rng() % 3; k > 0; --k) {
      static const char* const kWhen[] = {"at start", "at start", "at end", "over all"};
      conditions += std::string(" (") + kWhen[rng() % 4] + " (" + kComparisons[rng() % 4] + " " +
                    fluent() + " " + std::to_string(rng() % 8) + "))";
    }
    if (rng() % 3 == 0) conditions += " (at start (a" + std::to_string(rng() % 2) + "))";
    std::string effects = d == 0 ? " (at end (a0))" : (rng() % 2 == 0 ? " (at end (a1))" : "");
    for (auto k = 1 + rng() % 2; k > 0; --k) {
      const char* when = rng() % 2 == 0 ? "at start" : "at end";
      const auto kind = rng() % 5;
      const std::string amount = kind == 4 ? "?duration" : number();
      const char* op = kind == 0 ? "assign" : (kind % 2 == 0 ? "increase" : "decrease");
      effects += std::string(" (") + when + " (" + op + " " + fluent() + " " + amount + "))";
    }
    const std::string duration = rng() % 3 == 0 ? "(+ 1 " + fluent() + ")" : number();
    task.domain += " (:durative-action d" + std::to_string(d) + " :parameters () :duration (= ?duration " + duration +
                   ") :condition (and" + conditions + ") :effect (and" + effects + "))";
  }
  task.domain += ")";
  const std::string numeric_goal =
      rng() % 2 == 0 ? std::string(" (") + kComparisons[rng() % 4] + " " + fluent() + " " + std::to_string(rng() % 10) + ")" : "";
  // (f1) is sometimes undefined until an assignment: reading it before is invalid.
  const std::string f1 = rng() % 4 == 0 ? "" : " (= (f1) " + std::to_string(rng() % 8) + ")";
  task.problem = "(define (problem r) (:domain numbers) (:init (= (f0) " + std::to_string(rng() % 8) + ")" + f1 +
                 ") (:goal (and (a0)" + numeric_goal + ")))";
  return task;
}

// Every encoding that declares numeric fluents, on random numeric tasks: each plan validated as
// printed, alone and started from the search's plan; and where the latter (the best of the
// sequential search, large-neighbourhood search and the encoding) uses each action at most as
// often as the horizon at which the encoding alone proved no shorter plan, it is no shorter.
TEST(AllEncodings, EveryModelOfRandomNumericTasksIsAValidPlan) {
  std::mt19937 rng(2026);
  std::size_t planned = 0;
  std::size_t compared = 0;
  std::map<std::string, std::size_t> outcomes;
  for (int round = 0; round < 100; ++round) {
    const RandomTask task = random_numeric_task(rng);
    for (const std::string& encoding : names()) {
      if (!encodings::find_encoding(encoding)->supports(ground::TaskFeature::kNumericFluents)) continue;
      solve::SolveOptions options;
      options.encoding = encoding;
      options.time_limit_seconds = 2;
      options.max_horizon = 2;
      const auto seeded = solve_problem(pddl::parse_domain_text(task.domain), task.problem, "", options);
      options.search_first = false;
      const auto alone = solve_problem(pddl::parse_domain_text(task.domain), task.problem, "", options);
      for (const solve::SolveResult* r : {&seeded->result, &alone->result}) {
        EXPECT_NE(r->outcome, solve::Outcome::kRejectedPlan) << encoding << ": " << r->reason << "\n" << task.domain << "\n" << task.problem;
      }
      const solve::SolveResult& a = alone->result;
      const solve::SolveResult& b = seeded->result;
      ++outcomes[std::to_string(static_cast<int>(a.outcome)) + " " + solve::to_string(a.stop)];
      EXPECT_FALSE(a.outcome == solve::Outcome::kUnsolvable && b.outcome == solve::Outcome::kPlan) << task.domain << "\n" << task.problem;
      std::map<ground::ActionId, std::size_t> uses;
      std::size_t most = 0;
      for (const solve::TimedStep& step : b.plan.steps) most = std::max(most, ++uses[step.action]);
      // Every horizon up to the limit unsatisfiable, yet a plan within it exists: incomplete.
      EXPECT_FALSE(a.outcome != solve::Outcome::kPlan && a.stop == solve::StopReason::kHorizonLimit &&
                   b.outcome == solve::Outcome::kPlan && most <= options.max_horizon)
          << encoding << "\n" << seeded->text << task.domain << "\n" << task.problem;
      if (a.outcome != solve::Outcome::kPlan) continue;
      ++planned;
      if (b.outcome != solve::Outcome::kPlan || a.stats.proven_horizon == 0) continue;
      if (most > a.stats.proven_horizon) continue;
      ++compared;
      EXPECT_LE(a.plan.makespan, b.plan.makespan) << encoding << "\n" << task.domain << "\n" << task.problem;
    }
  }
  std::string counts;
  for (const auto& [what, n] : outcomes) counts += what + ": " + std::to_string(n) + "\n";
  EXPECT_GE(planned, 30U) << counts;
  EXPECT_GE(compared, 10U) << counts;
  std::cout << counts << planned << " planned, " << compared << " compared with the search's start\n";
}

// And with conditional effects, whose firing every encoding that declares them decides from
// the state where the condition is read.
TEST(AllEncodings, EveryModelOfRandomTasksWithConditionalEffectsIsAValidPlan) {
  EXPECT_GE(solve_random_tasks(200, {false, true}), 80U);
}

}  // namespace
}  // namespace dartplan::testing
