// What the grounder makes of hand-written fixtures, the paper's six-point example and a
// published instance, and what it rejects or leaves out, and says so.

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>

#include "dartplan/ground/fluent_values.hpp"
#include "dartplan/ground/grounder.hpp"
#include "dartplan/ground/interference.hpp"
#include "dartplan/ground/simplifier.hpp"
#include "dartplan/ground/unit_durations.hpp"
#include "support/pddl_fixtures.hpp"

namespace dartplan::testing {
namespace {

using ground::GroundAction;
using ground::GroundTask;

struct Grounded {
  pddl::Domain domain;
  pddl::Problem problem;
  GroundTask task;
  ground::GroundingStats stats;
};

// Parses and grounds; the task points into the parsed structures, so they travel together.
std::unique_ptr<Grounded> ground_files(const std::string& domain, const std::string& problem) {
  auto g = std::make_unique<Grounded>();
  g->domain = pddl::parse_domain_file(domain);
  g->problem = pddl::parse_problem_file(g->domain, problem);
  g->task = ground::ground(g->domain, g->problem, &g->stats);
  return g;
}

std::unique_ptr<Grounded> ground_fixture(const std::string& name) {
  const std::string dir = source_dir() + "/tests/fixtures/grounding/";
  return ground_files(dir + name + "-domain.pddl", dir + name + "-problem.pddl");
}

std::unique_ptr<Grounded> ground_text(const std::string& domain, const std::string& problem) {
  auto g = std::make_unique<Grounded>();
  g->domain = pddl::parse_domain_text(domain);
  g->problem = pddl::parse_problem_text(g->domain, problem);
  g->task = ground::ground(g->domain, g->problem, &g->stats);
  return g;
}

const GroundAction* find_action(const GroundTask& task, const std::string& name) {
  for (const GroundAction& a : task.actions) {
    if (ground::action_name(task, a) == name) return &a;
  }
  return nullptr;
}

std::set<std::string> literal_names(const GroundTask& task, const ground::Conjunction& c) {
  std::set<std::string> names;
  for (const ground::Literal& l : c.literals) {
    const std::string atom = ground::atom_name(task, task.atom(l.atom));
    names.insert(l.positive ? atom : "(not " + atom + ")");
  }
  return names;
}

TEST(Grounder, SixPointExampleHasEveryActionOfThePapersPlanWithItsDuration) {
  const auto g = ground_files(source_dir() + "/domains/railway/domain.pddl",
                              source_dir() + "/problems/railway/example.pddl");
  const std::map<std::string, std::string> plan{
      {"(drive-train t1 a b broad)", "60.000"},    {"(turnout e d c)", "1.000"},
      {"(drive-train t2 f e meter)", "36.364"},    {"(drive-train t2 e c meter)", "13.636"},
      {"(turnout e c d)", "1.000"},                {"(board-passengers t2 s1 c)", "3.000"},
      {"(drive-train t1 b d broad)", "10.000"},    {"(turnout b d c)", "1.000"},
      {"(board-passengers t1 s1 d)", "2.000"},     {"(drive-train t2 c b meter)", "9.091"},
      {"(drive-train t1 d e broad)", "15.000"},    {"(drive-train t2 b a meter)", "54.545"},
      {"(drive-train t1 e f broad)", "40.000"}};
  for (const auto& [name, duration] : plan) {
    const GroundAction* action = find_action(g->task, name);
    ASSERT_NE(action, nullptr) << name;
    ASSERT_TRUE(action->duration.fixed()) << name;
    EXPECT_EQ(action->duration.lower->to_decimal(3), duration) << name;
  }
  // 40 km at 1.1 km/min, exactly.
  EXPECT_EQ(*find_action(g->task, "(drive-train t2 f e meter)")->duration.lower, Rational(400, 11));
  EXPECT_TRUE(g->task.solvable_in_relaxation());
}

TEST(Grounder, PublishedInstanceP1MatchesTheCountByHand) {
  const std::string shared = shared_dir();
  if (shared.empty()) GTEST_SKIP() << "../shared is absent";
  const auto g = ground_files(source_dir() + "/domains/railway/domain.pddl",
                              shared + "/benchmarks/railway/nominal/p1.pddl");
  // Each of the 3 trains may only depart from its start and its boarding point (the only points
  // with train-not-blocked facts), one segment apart: 2 drives each. One boarding each. Two
  // junctions with two alternatives each: 4 turnouts. Nothing else has an instance.
  std::map<std::string, std::size_t> per_schema;
  for (std::size_t s = 0; s < g->domain.actions.size(); ++s) per_schema[g->domain.actions[s].name] = g->stats.actions_per_schema[s];
  EXPECT_EQ(per_schema["drive-train"], 6U);
  EXPECT_EQ(per_schema["board-passengers"], 3U);
  EXPECT_EQ(per_schema["turnout"], 4U);
  EXPECT_EQ(g->task.actions.size(), 13U);
  EXPECT_EQ(g->task.happenings.size(), 26U);
  EXPECT_NE(find_action(g->task, "(drive-train t1 p5 p6 broad)"), nullptr);
  EXPECT_NE(find_action(g->task, "(turnout p11 p13 p12)"), nullptr);
}

TEST(Grounder, ReportsTheGoalAtomsNoTrackOfTheRightGaugeReaches) {
  const std::string dir = source_dir() + "/tests/fixtures/grounding/";
  const auto g = ground_files(source_dir() + "/domains/railway/domain.pddl", dir + "unreachable-problem.pddl");
  EXPECT_FALSE(g->task.solvable_in_relaxation());
  ASSERT_EQ(g->task.unreachable_goal_atoms.size(), 1U);
  EXPECT_EQ(ground::atom_name(g->task, g->task.unreachable_goal_atoms[0]), "(train-at t1 c)");
  EXPECT_TRUE(g->task.actions.empty());  // a meter-gauge train on broad track goes nowhere
}

TEST(Grounder, AStaticGoalAtomThatIsFalseIsUnreachable) {
  const auto g = ground_text(R"((define (domain d) (:requirements :strips)
      (:predicates (link ?a ?b) (at ?a))
      (:action go :parameters (?a ?b) :precondition (and (at ?a) (link ?a ?b)) :effect (and (at ?b) (not (at ?a))))))",
                             R"((define (problem p) (:domain d) (:objects x y)
      (:init (at x) (link x y)) (:goal (and (at y) (link y x)))))");
  EXPECT_FALSE(g->task.solvable_in_relaxation());
  ASSERT_EQ(g->task.unreachable_goal_atoms.size(), 1U);
  EXPECT_EQ(ground::atom_name(g->task, g->task.unreachable_goal_atoms[0]), "(link y x)");
}

TEST(Grounder, KeepsNegativePreconditionsAndFoldsStaticOnesAndEquality) {
  const auto g = ground_fixture("negative");
  const GroundAction* go = find_action(g->task, "(go r1 k1 k2)");
  ASSERT_NE(go, nullptr);
  EXPECT_EQ(literal_names(g->task, g->task.happening(go->start).condition),
            (std::set<std::string>{"(in r1 k1)", "(not (busy r1))"}));
  EXPECT_EQ(find_action(g->task, "(go r1 k1 k1)"), nullptr);  // (not (= ?a ?b))
  EXPECT_EQ(find_action(g->task, "(go r1 k2 k3)"), nullptr);  // (not (locked k2 k3)) is false for ever
  EXPECT_NE(find_action(g->task, "(go r2 k4 k3)"), nullptr);
}

TEST(Grounder, GroundsConditionalEffectsWithTheirConditionsByTime) {
  const auto g = ground_fixture("conditional");
  const GroundAction* flip = find_action(g->task, "(flip s1)");
  ASSERT_NE(flip, nullptr);
  const ground::Happening& happening = g->task.happening(flip->start);
  ASSERT_EQ(happening.conditional.size(), 1U);
  EXPECT_EQ(literal_names(g->task, happening.conditional[0].at_start), (std::set<std::string>{"(not (broken l1))"}));
  ASSERT_EQ(happening.conditional[0].effects.adds.size(), 1U);
  EXPECT_EQ(ground::atom_name(g->task, g->task.atom(happening.conditional[0].effects.adds[0])), "(glowing l1)");
  EXPECT_TRUE(g->task.happening(find_action(g->task, "(flip s3)")->start).conditional.empty());  // wires nothing

  const GroundAction* test = find_action(g->task, "(test s1)");
  ASSERT_NE(test, nullptr);
  const ground::Happening& end = g->task.happening(test->end);
  // (logged s1) if tested at start; (broken l) if glowing at end, for the two lamps that can glow.
  ASSERT_EQ(end.conditional.size(), 3U);
  EXPECT_EQ(literal_names(g->task, end.conditional[0].at_start), (std::set<std::string>{"(tested s1)"}));
  EXPECT_EQ(literal_names(g->task, end.conditional[1].at_end), (std::set<std::string>{"(glowing l1)"}));
}

TEST(Grounder, FoldsStaticNumbersAndKeepsChangingFluents) {
  const auto g = ground_fixture("numeric");
  EXPECT_EQ(find_action(g->task, "(drive small x y)"), nullptr);  // (> (capacity small) 2) is false
  const GroundAction* drive = find_action(g->task, "(drive big x y)");
  ASSERT_NE(drive, nullptr);
  EXPECT_EQ(*drive->duration.lower, Rational(8));  // 12 / 1.5
  const ground::Happening& start = g->task.happening(drive->start);
  ASSERT_EQ(start.condition.numeric.size(), 1U);
  const ground::NumericCondition& fuel = start.condition.numeric[0];
  EXPECT_EQ(fuel.comparison, pddl::Comparison::kGreaterEqual);
  ASSERT_EQ(fuel.lhs.kind, ground::GroundExpr::Kind::kFluent);
  EXPECT_EQ(ground::fluent_name(g->task, g->task.fluent(fuel.lhs.fluent)), "(fuel big)");
  EXPECT_EQ(*g->task.fluent(fuel.lhs.fluent).initial, Rational(30));
  ASSERT_TRUE(fuel.rhs.is_constant());
  EXPECT_EQ(fuel.rhs.constant, Rational(12));
  // (increase (driven) ?duration): the duration is fixed, so the update is the number 8.
  const ground::Happening& end = g->task.happening(drive->end);
  ASSERT_EQ(end.effects.numeric.size(), 1U);
  EXPECT_EQ(end.effects.numeric[0].op, pddl::AssignOp::kIncrease);
  ASSERT_TRUE(end.effects.numeric[0].value.is_constant());
  EXPECT_EQ(end.effects.numeric[0].value.constant, Rational(8));
}

TEST(Grounder, TimedLiteralsAreReachableAndSortedByTime) {
  const auto g = ground_fixture("tils");
  ASSERT_EQ(g->task.timed_literals.size(), 3U);
  EXPECT_EQ(g->task.timed_literals[0].time, Rational(5));
  EXPECT_EQ(g->task.timed_literals[2].time, Rational(20));
  EXPECT_FALSE(g->task.timed_literals[2].literal.positive);
  EXPECT_NE(find_action(g->task, "(ship a)"), nullptr);  // needs the window, which opens at 10
  EXPECT_EQ(find_action(g->task, "(ship b)"), nullptr);  // b is not waiting
  EXPECT_EQ(find_action(g->task, "(rest)"), nullptr);    // a holiday never starts
}

TEST(Grounder, KeepsRequiredConcurrencyAndDropsWhatCannotFinishOrChangesNothing) {
  const auto g = ground_fixture("concurrency");
  EXPECT_NE(find_action(g->task, "(mend f1)"), nullptr);  // light comes only from a burning match
  EXPECT_EQ(find_action(g->task, "(conjure f1)"), nullptr);  // magic needs a wand, and there is none
  EXPECT_EQ(find_action(g->task, "(look f1)"), nullptr);     // no effects
  EXPECT_EQ(g->stats.dropped_unfinishable, 2U);              // conjure f1 and f2 start, never end
  const GroundAction* mend = find_action(g->task, "(mend f1)");
  EXPECT_EQ(g->task.happening(mend->start).layer, 0U);
  EXPECT_EQ(g->task.happening(mend->end).layer, 1U);  // light is reached in layer 1
}

TEST(Grounder, BindsParametersThatOnlyInvariantsMentionWithoutEnumeratingThem) {
  const auto g = ground_fixture("overall");
  // (store h2 c2 p2): power 0 gives a division by zero; p2 is a dock.
  EXPECT_EQ(find_action(g->task, "(store h2 c2 p2)"), nullptr);
  const GroundAction* store = find_action(g->task, "(store h1 c1 p1)");
  ASSERT_NE(store, nullptr);
  EXPECT_EQ(*store->duration.lower, Rational(2));
  // Hoists never move: (at h1 p1) is folded away, not kept as a condition.
  EXPECT_EQ(literal_names(g->task, store->invariant), (std::set<std::string>{"(lifting h1 c1)"}));
  ASSERT_EQ(g->stats.warnings.size(), 1U);
  EXPECT_NE(g->stats.warnings[0].message.find("is undefined, first (store h2 c2 p2) (divides by zero)"), std::string::npos)
      << g->stats.warnings[0].message;
}

TEST(Grounder, DropsActionsWithoutAPositiveDurationAndSaysWhere) {
  const auto g = ground_text(R"((define (domain d) (:requirements :typing :durative-actions :numeric-fluents)
  (:types place)
  (:predicates (at ?p - place))
  (:functions (distance ?a ?b - place))
  (:durative-action go :parameters (?a ?b - place)
    :duration (= ?duration (distance ?a ?b))
    :condition (at start (at ?a)) :effect (and (at start (not (at ?a))) (at end (at ?b))))))",
                             R"((define (problem p) (:domain d) (:objects x y z - place)
  (:init (at x) (= (distance x x) 0) (= (distance x y) 5) (= (distance y x) 5) (= (distance y y) 0))
  (:goal (at y))))");
  EXPECT_NE(find_action(g->task, "(go x y)"), nullptr);
  EXPECT_EQ(find_action(g->task, "(go x x)"), nullptr);
  ASSERT_EQ(g->stats.warnings.size(), 2U);  // one per reason: not positive, undefined
  EXPECT_EQ(g->stats.warnings[0].loc.line, 6U);
  EXPECT_EQ(g->stats.warnings[0].loc.col, 15U);
  std::size_t dropped = 0;
  for (const ground::GroundingWarning& w : g->stats.warnings) dropped += w.count;
  EXPECT_EQ(dropped, 4U);  // go x x, go y y (zero), go x z, go y z (no distance)
}

template <class E>
void expect_grounding_error(const std::string& domain, const std::string& problem, std::uint32_t line,
                            std::uint32_t col, const std::string& gist) {
  const pddl::Domain d = pddl::parse_domain_text(domain);
  const pddl::Problem p = pddl::parse_problem_text(d, problem);
  expect_error<E>([&] { (void)ground::ground(d, p); }, line, col, gist);
}

const char* kPlainProblem = "(define (problem p) (:domain d) (:objects a b c d e f g h i j) (:init (q a)) (:goal (q b)))";

TEST(Grounder, NamesWhatItDoesNotSupportAndWhere) {
  expect_grounding_error<pddl::UnsupportedFeature>(R"((define (domain d) (:requirements :derived-predicates)
  (:predicates (q ?x) (r ?x))
  (:derived (r ?x) (q ?x))))", kPlainProblem, 3, 3, "derived predicates");

  expect_grounding_error<pddl::UnsupportedFeature>(R"((define (domain d)
  (:requirements :durative-actions :numeric-fluents :continuous-effects)
  (:predicates (q ?x)) (:functions (level))
  (:durative-action fill :parameters (?x) :duration (= ?duration 2) :condition (at start (q ?x))
    :effect (increase (level) (* #t 2)))))", kPlainProblem, 5, 13, "continuous effects");

  expect_grounding_error<pddl::UnsupportedFeature>(R"((define (domain d)
  (:requirements :durative-actions :numeric-fluents :duration-inequalities)
  (:predicates (q ?x)) (:functions (fuel))
  (:durative-action burn :parameters (?x) :duration (at end (<= ?duration (fuel))) :condition (at start (q ?x))
    :effect (at end (decrease (fuel) 1)))))",
                                                   "(define (problem p) (:domain d) (:objects a) (:init (q a) (= (fuel) 3)) (:goal (q a)))",
                                                   4, 61, "the at-end duration constraint of (burn a) depends on fluents the plan changes");

  expect_grounding_error<pddl::UnsupportedFeature>(R"((define (domain d) (:requirements :adl)
  (:predicates (q ?x) (r ?x) (s))
  (:action big :parameters () :precondition (forall (?x) (or (q ?x) (r ?x))) :effect (s))))", kPlainProblem, 3, 45,
                                                   "more than 256 alternatives");

  expect_grounding_error<pddl::UnsupportedFeature>(R"((define (domain d) (:requirements :adl :numeric-fluents)
  (:predicates (q ?x) (r ?x)) (:functions (count))
  (:action tally :parameters (?x) :precondition (q ?x)
    :effect (when (or (q ?x) (r ?x)) (increase (count) 1)))))", kPlainProblem, 4, 13,
                                                   "numeric effect under a disjunctive 'when'");
}

// The indexes say exactly who reads, adds and deletes each atom, as the happenings do.
TEST(Grounder, IndexesAgreeWithTheHappenings) {
  for (const char* name : {"conditional", "numeric", "negative", "concurrency", "overall"}) {
    const auto g = ground_fixture(name);
    const GroundTask& task = g->task;
    std::set<std::pair<std::size_t, std::size_t>> readers, adders, deleters, fluent_writers;
    auto read = [&](const ground::Conjunction& c, ground::HappeningId h) {
      for (const ground::Literal& l : c.literals) readers.emplace(l.atom.index(), h.index());
    };
    for (const GroundAction& action : task.actions) {
      for (const ground::HappeningId h : {action.start, action.end}) {
        const ground::Happening& happening = task.happening(h);
        read(happening.condition, h);
        read(action.invariant, h);
        for (const ground::AtomId a : happening.effects.adds) adders.emplace(a.index(), h.index());
        for (const ground::AtomId a : happening.effects.deletes) deleters.emplace(a.index(), h.index());
        for (const auto& n : happening.effects.numeric) fluent_writers.emplace(n.fluent.index(), h.index());
        for (const ground::ConditionalEffect& c : happening.conditional) {
          read(c.at_start, h);
          read(c.over_all, h);
          read(c.at_end, h);
          if (happening.kind == ground::Happening::Kind::kEnd) {
            read(c.at_start, action.start);
            read(c.over_all, action.start);
          }
          for (const ground::AtomId a : c.effects.adds) adders.emplace(a.index(), h.index());
          for (const ground::AtomId a : c.effects.deletes) deleters.emplace(a.index(), h.index());
        }
      }
    }
    auto flatten = [](const auto& index, const auto& keys) {
      std::set<std::pair<std::size_t, std::size_t>> out;
      for (const auto k : keys.ids()) {
        const auto values = index[k];
        EXPECT_TRUE(std::is_sorted(values.begin(), values.end()));
        for (const ground::HappeningId h : values) EXPECT_TRUE(out.emplace(k.index(), h.index()).second) << "duplicate entry";
      }
      return out;
    };
    EXPECT_EQ(flatten(task.atom_readers, task.atoms), readers) << name;
    EXPECT_EQ(flatten(task.atom_adders, task.atoms), adders) << name;
    EXPECT_EQ(flatten(task.atom_deleters, task.atoms), deleters) << name;
    EXPECT_EQ(flatten(task.fluent_writers, task.fluents), fluent_writers) << name;
  }
}

// Airport's kind of condition: "no other segment this one blocks is occupied", over all
// segments. The static antecedent guards the consequent instead of splitting the condition, so
// the ground action requires exactly the blocked segments free; the others it mentions are still
// read, as the validator counts every atom a condition mentions (so are the atoms of a
// disjunct its variant does not need).
TEST(Grounder, GuardsImplicationsByStaticAntecedentsAndReadsWhatTheyMention) {
  std::string segments, blocks;
  for (int i = 0; i < 12; ++i) segments += " s" + std::to_string(i);
  for (int i = 0; i < 3; ++i) blocks += " (blocks s0 s" + std::to_string(i + 1) + ")";
  const auto g = ground_text(R"((define (domain apron) (:requirements :typing :adl :durative-actions)
  (:types segment)
  (:predicates (blocks ?a ?b - segment) (occupied ?s - segment) (lit) (dark) (at ?s - segment))
  (:durative-action enter :parameters (?to - segment) :duration (= ?duration 2)
    :condition (and (over all (forall (?s - segment) (imply (and (blocks ?to ?s) (not (= ?s ?to))) (not (occupied ?s)))))
                    (at start (or (lit) (dark))))
    :effect (at end (at ?to)))
  (:action park :parameters (?s - segment) :precondition () :effect (occupied ?s))
  (:action switch :parameters () :precondition () :effect (and (lit) (not (dark))))))",
                             "(define (problem p) (:domain apron) (:objects" + segments + " - segment) (:init (dark)" + blocks +
                                 ") (:goal (at s0)))");
  std::vector<const GroundAction*> enters;
  for (const GroundAction& a : g->task.actions) {
    if (ground::action_name(g->task, a).starts_with("(enter s0)")) enters.push_back(&a);
  }
  ASSERT_EQ(enters.size(), 2U);  // (lit) or (dark): two variants, not 2^12 times that
  const auto touches = ground::atom_touches(g->task);
  for (const GroundAction* enter : enters) {
    EXPECT_EQ(literal_names(g->task, enter->invariant),
              (std::set<std::string>{"(not (occupied s1))", "(not (occupied s2))", "(not (occupied s3))"}));
    std::set<std::string> read;
    for (const ground::AtomTouch& t : touches[enter->start]) {
      if ((t.roles & ground::kRead) != 0) read.insert(ground::atom_name(g->task, g->task.atom(t.atom)));
    }
    for (int i = 0; i < 12; ++i) EXPECT_EQ(read.count("(occupied s" + std::to_string(i) + ")"), 1U) << i;
    EXPECT_EQ(read.count("(lit)"), 1U);
    EXPECT_EQ(read.count("(dark)"), 1U);
  }
}

TEST(Grounder, SplitsDisjunctionsIntoVariantsAndDropsSubsumedOnes) {
  const auto g = ground_fixture("disjunction");
  // (prepare a1 s1): (lit s1) or (powered); (imply (key ?s) (lit ?s)) on the static `key` does
  // not split (its consequent is guarded by it); the variant (powered)(lit s1) of (prepare a2 s2),
  // where key holds, is subsumed by (lit s2), and so is one variant of (power-up a2 s2).
  std::vector<std::set<std::string>> variants;
  for (const GroundAction& a : g->task.actions) {
    if (ground::action_name(g->task, a) == "(prepare a1 s1)") variants.push_back(literal_names(g->task, g->task.happening(a.start).condition));
  }
  EXPECT_EQ(variants, (std::vector<std::set<std::string>>{{"(lit s1)"}, {"(powered)"}}));
  EXPECT_EQ(g->stats.dropped_subsumed, 2U);
}

}  // namespace
}  // namespace dartplan::testing

namespace dartplan::testing {
namespace {

// A conditional effect's `over all` condition is a need like its others: simplifying must keep
// the action that makes it true (it once dropped `switch` as irrelevant, then the condition as
// false for ever, then the goal as unreachable — calling a solvable task unsolvable).
TEST(Simplifier, KeepsWhatAConditionalEffectNeedsOverAll) {
  const auto g = ground_text(R"((define (domain lamp) (:requirements :durative-actions :conditional-effects)
  (:predicates (power) (lit))
  (:durative-action glow :parameters () :duration (= ?duration 4) :condition ()
    :effect (when (over all (power)) (at end (lit))))
  (:durative-action switch :parameters () :duration (= ?duration 1) :condition () :effect (at end (power)))))",
                             "(define (problem p) (:domain lamp) (:init) (:goal (lit)))");
  const GroundTask simplified = ground::simplify(g->task);
  ASSERT_EQ(simplified.actions.size(), 2U);
  ASSERT_TRUE(simplified.solvable_in_relaxation());
  const GroundAction* glow = find_action(simplified, "(glow)");
  ASSERT_NE(glow, nullptr);
  ASSERT_EQ(simplified.happening(glow->end).conditional.size(), 1U);
  EXPECT_EQ(simplified.happening(glow->end).conditional[0].over_all.literals.size(), 1U);
}

// A duration on a fluent the plan changes is read where the action starts: kept as an
// expression beside the static bounds, and read by the start, so it interferes there.
TEST(Grounder, KeepsDurationsReadFromTheStateForTheStart) {
  const auto g = ground_files(source_dir() + "/tests/fixtures/solve/recharge-domain.pddl",
                              source_dir() + "/tests/fixtures/solve/recharge-problem.pddl");
  const GroundAction* recharge = find_action(g->task, "(recharge r b)");
  ASSERT_NE(recharge, nullptr);
  EXPECT_FALSE(recharge->duration.lower);
  EXPECT_FALSE(recharge->duration.fixed());
  ASSERT_EQ(recharge->duration.by_state.size(), 1U);
  const ground::StateDuration& d = recharge->duration.by_state[0];
  EXPECT_EQ(d.comparison, pddl::Comparison::kEqual);
  ground::FluentValues values = ground::initial_fluent_values(g->task);
  EXPECT_EQ(ground::evaluate(d.value, values), Rational(3, 2));  // (10 - 7) / 2
  EXPECT_EQ(ground::duration_in_state(recharge->duration, 1, ground::kUnboundedUnits, values), 1500);
  bool start_reads_energy = false;
  const auto touches = ground::fluent_touches(g->task);
  for (const ground::FluentTouch& t : touches[recharge->start]) {
    start_reads_energy = start_reads_energy ||
                         (ground::fluent_name(g->task, g->task.fluent(t.fluent)) == "(energy r)" && t.roles == ground::kFluentRead);
  }
  EXPECT_TRUE(start_reads_energy);
  // The update uses the duration as the plan prints it: 4.5 at rate 2 from energy 1 is 9.
  const ground::Happening& end = g->task.happening(recharge->end);
  for (auto& v : values) v = Rational(1);
  ASSERT_TRUE(ground::apply(end.effects.numeric, values, Rational(9, 2)));
  EXPECT_EQ(values[end.effects.numeric[0].fluent.index()], Rational(10));
}

// The recharge changes no atom the goal needs, only the energy the moves read: it stays.
TEST(Simplifier, KeepsWhatChangesAFluentAConditionReads) {
  const auto g = ground_files(source_dir() + "/tests/fixtures/solve/recharge-domain.pddl",
                              source_dir() + "/tests/fixtures/solve/recharge-problem.pddl");
  const GroundTask simplified = ground::simplify(g->task);
  EXPECT_NE(find_action(simplified, "(recharge r a)"), nullptr);
  EXPECT_NE(find_action(simplified, "(recharge r b)"), nullptr);
}

TEST(FluentValues, RoundDurationsAsPrintedAndApplyUpdatesFromTheStateBefore) {
  const auto g = ground_text(R"((define (domain d) (:requirements :durative-actions :numeric-fluents :duration-inequalities)
  (:predicates (q))
  (:functions (x) (y))
  (:durative-action swap :parameters () :duration (and (>= ?duration (/ (x) 3)) (<= ?duration (y)))
    :condition (at start (q)) :effect (and (at end (assign (x) (y))) (at end (assign (y) (x))) (at end (increase (x) 1))))))",
                             "(define (problem p) (:domain d) (:init (q) (= (x) 1) (= (y) 5)) (:goal (q)))");
  const GroundAction* swap = find_action(g->task, "(swap)");
  ASSERT_NE(swap, nullptr);
  ground::FluentValues values = ground::initial_fluent_values(g->task);
  // At least 1/3 (up to 0.334), at most 5: the shortest.
  EXPECT_EQ(ground::duration_in_state(swap->duration, 1, ground::kUnboundedUnits, values), 334);
  EXPECT_EQ(ground::duration_in_state(swap->duration, 1, 300, values), std::nullopt);  // a static bound below it
  // Both amounts from before: x := 5 then + 1, y := 1.
  ASSERT_TRUE(ground::apply(g->task.happening(swap->end).effects.numeric, values, std::nullopt));
  std::map<std::string, Rational> named;
  for (const ground::FluentId f : g->task.fluents.ids()) named[ground::fluent_name(g->task, g->task.fluent(f))] = *values[f.index()];
  EXPECT_EQ(named["(x)"], Rational(6));
  EXPECT_EQ(named["(y)"], Rational(1));
  // A comparison of a fluent without a value fails, as the validator counts it.
  ground::NumericCondition positive;
  positive.comparison = pddl::Comparison::kGreater;
  positive.lhs.kind = ground::GroundExpr::Kind::kFluent;
  positive.lhs.fluent = ground::FluentId{std::size_t{0}};
  EXPECT_TRUE(ground::holds({positive}, values));
  values[0].reset();
  EXPECT_FALSE(ground::holds({positive}, values));
}

}  // namespace
}  // namespace dartplan::testing
