// One fixture per construct of a PDDL 2.1 domain, asserting on the parsed structure.

#include <gtest/gtest.h>

#include "dartplan/pddl/parser.hpp"
#include "support/pddl_fixtures.hpp"

namespace dartplan::pddl {
namespace {

using testing::action_named;
using testing::condition_text;
using testing::effect_text;

Domain domain_with(const std::string& body, const std::string& head = "") {
  return parse_domain_text("(define (domain d) " + head + body + ")");
}

TEST(DomainParser, NameAndEveryRequirementFlag) {
  const Domain domain = parse_domain_text(R"((define (domain Rail)
    (:requirements :strips :typing :negative-preconditions :disjunctive-preconditions :equality
      :existential-preconditions :universal-preconditions :quantified-preconditions
      :conditional-effects :fluents :adl :durative-actions :duration-inequalities
      :continuous-effects :numeric-fluents :derived-predicates :timed-initial-literals
      :action-costs :object-fluents :preferences :constraints :time)))");
  EXPECT_EQ(domain.name, "rail");
  EXPECT_EQ(domain.requirements.declared.size(), 22U);
  EXPECT_TRUE(domain.requirements.has(Requirement::kDurativeActions));
  EXPECT_TRUE(domain.requirements.has(Requirement::kContinuousEffects));
  EXPECT_EQ(domain.requirements.declared.front(), Requirement::kStrips);
}

TEST(DomainParser, TypeHierarchyWithImplicitSupertypesAndEither) {
  const Domain domain = domain_with(R"(
    (:requirements :typing)
    (:types truck plane - vehicle vehicle - locatable place
            area - object area - surface crate - (either surface locatable)))");
  const auto id = [&](const char* name) { return *domain.type_index.find(name); };
  ASSERT_EQ(domain.types.size(), 9U);  // object + 8 named
  EXPECT_EQ(domain.types[0].name, "object");
  EXPECT_TRUE(domain.is_subtype(id("truck"), id("locatable")));
  EXPECT_TRUE(domain.is_subtype(id("truck"), kObjectType));
  EXPECT_FALSE(domain.is_subtype(id("locatable"), id("truck")));
  EXPECT_FALSE(domain.is_subtype(id("place"), id("locatable")));
  // Listed twice, area has both supertypes (the IPC 2006 storage domain does this).
  EXPECT_TRUE(domain.is_subtype(id("area"), id("surface")));
  EXPECT_TRUE(domain.is_subtype(id("crate"), id("surface")));
  EXPECT_TRUE(domain.is_subtype(id("crate"), id("locatable")));
  EXPECT_EQ(domain.types[id("surface").index()].parents, std::vector<TypeId>{kObjectType});
}

TEST(DomainParser, ConstantsPredicatesAndFunctions) {
  const Domain domain = domain_with(R"(
    (:types loc)
    (:constants home depot - loc nothing)
    (:predicates (at ?x - object ?l - loc) (ready) (road ?a ?b - loc))
    (:functions (dist ?a ?b - loc) - number (counter) (cost ?l - loc)))");
  ASSERT_EQ(domain.constants.size(), 3U);
  EXPECT_EQ(domain.constants[1].name, "depot");
  EXPECT_EQ(domain.type_name(domain.constants[1].types), "loc");
  EXPECT_EQ(domain.type_name(domain.constants[2].types), "object");
  ASSERT_EQ(domain.predicates.size(), 3U);
  EXPECT_EQ(domain.predicates[0].params.size(), 2U);
  EXPECT_EQ(domain.predicates[0].params[1].name, "?l");
  EXPECT_TRUE(domain.predicates[1].params.empty());
  EXPECT_EQ(domain.type_name(domain.predicates[2].params[0].types), "loc");
  ASSERT_EQ(domain.functions.size(), 3U);
  EXPECT_EQ(domain.functions[0].params.size(), 2U);
  EXPECT_TRUE(domain.functions[1].params.empty());
  EXPECT_EQ(domain.functions[2].name, "cost");
}

TEST(DomainParser, InstantaneousActionWithEveryConditionConnective) {
  const Domain domain = domain_with(R"(
    (:types loc)
    (:constants home - loc)
    (:predicates (at ?l - loc) (road ?a ?b - loc) (visited ?l - loc) (open))
    (:functions (fuel) (dist ?a ?b - loc))
    (:action move
      :parameters (?from ?to - loc)
      :precondition (and (at ?from) (not (= ?from ?to)) (or (road ?from ?to) (road ?to ?from))
                         (imply (open) (visited home))
                         (exists (?x - loc) (road ?x ?to))
                         (forall (?y - loc) (not (visited ?y)))
                         (>= (fuel) (* 2 (dist ?from ?to))) (< (- (fuel)) 10))
      :effect (and (not (at ?from)) (at ?to))))", "");
  const Action& move = action_named(domain, "move");
  EXPECT_FALSE(move.durative);
  EXPECT_EQ(move.num_parameters, 2U);
  ASSERT_EQ(move.variables.size(), 4U);  // two parameters and two quantified variables
  EXPECT_EQ(move.variables[2].name, "?x");
  EXPECT_EQ(condition_text(domain, move),
            "(and (at ?from) (not (= ?from ?to)) (or (road ?from ?to) (road ?to ?from)) "
            "(imply (open) (visited home)) (exists (?x - loc) (road ?x ?to)) "
            "(forall (?y - loc) (not (visited ?y))) (>= (fuel) (* 2 (dist ?from ?to))) "
            "(< (- (fuel)) 10))");
  const Condition& equality = move.condition.children[1].children[0];
  EXPECT_EQ(equality.kind, Condition::Kind::kEquals);
  EXPECT_TRUE(equality.terms[0].is_variable());
  EXPECT_EQ(move.condition.children[7].operands[0].kind, NumericExpr::Kind::kNegate);
}

TEST(DomainParser, EffectsAddDeleteForallWhenAndNumeric) {
  const Domain domain = domain_with(R"(
    (:predicates (p ?x) (q ?x) (r))
    (:functions (f) (g ?x))
    (:action a :parameters (?o)
      :precondition ()
      :effect (and (p ?o) (not (q ?o))
                   (forall (?z) (when (and (p ?z) (r)) (not (p ?z))))
                   (assign (f) 1) (increase (f) (g ?o)) (decrease (g ?o) 2.5)
                   (scale-up (f) 2) (scale-down (f) (+ 1 2 3)))))");
  const Action& a = domain.actions.front();
  EXPECT_EQ(a.condition.kind, Condition::Kind::kAnd);
  EXPECT_TRUE(a.condition.children.empty());
  EXPECT_EQ(effect_text(domain, a),
            "(and (p ?o) (not (q ?o)) (forall (?z - object) (when (and (p ?z) (r)) (not (p ?z)))) "
            "(assign (f) 1) (increase (f) (g ?o)) (decrease (g ?o) 2.5) (scale-up (f) 2) "
            "(scale-down (f) (+ 1 2 3)))");
  EXPECT_EQ(a.effect.children[5].op, AssignOp::kDecrease);
  EXPECT_DOUBLE_EQ(a.effect.children[5].value.number.value, 2.5);
}

TEST(DomainParser, DurativeActionTimedConditionsAndEffects) {
  const Domain domain = parse_domain_text(testing::kLogisticsDomain);
  const Action& drive = action_named(domain, "drive");
  EXPECT_TRUE(drive.durative);
  ASSERT_EQ(drive.duration.size(), 1U);
  EXPECT_EQ(drive.duration[0].comparison, Comparison::kEqual);
  EXPECT_EQ(drive.duration[0].value.kind, NumericExpr::Kind::kDivide);
  EXPECT_EQ(condition_text(domain, drive), "(and (at start (at ?t ?from)) (over all (link ?from ?to)))");
  EXPECT_EQ(effect_text(domain, drive),
            "(and (at start (not (at ?t ?from))) (at end (at ?t ?to)) "
            "(at end (decrease (fuel ?t) (distance ?from ?to))))");
  EXPECT_EQ(drive.condition.children[1].time, TimeSpec::kOverAll);
}

TEST(DomainParser, DurationInequalitiesAndDurationInFormulas) {
  const Domain domain = domain_with(R"(
    (:predicates (p))
    (:functions (lo) (hi) (energy))
    (:durative-action work :parameters ()
      :duration (and (>= ?duration (lo)) (<= ?duration (hi)) (at end (<= ?duration 100)))
      :condition (at start (>= (energy) ?duration))
      :effect (and (at end (p)) (at end (decrease (energy) ?duration)))))");
  const Action& work = domain.actions.front();
  ASSERT_EQ(work.duration.size(), 3U);
  EXPECT_EQ(work.duration[0].comparison, Comparison::kGreaterEqual);
  EXPECT_EQ(work.duration[1].comparison, Comparison::kLessEqual);
  EXPECT_EQ(work.duration[2].time, TimeSpec::kAtEnd);
  EXPECT_EQ(condition_text(domain, work), "(at start (>= (energy) ?duration))");
  EXPECT_EQ(work.effect.children[1].children[0].value.kind, NumericExpr::Kind::kDuration);
}

TEST(DomainParser, DurationWrittenValueFirstIsMirrored) {
  const Domain domain = domain_with(R"(
    (:durative-action w :parameters () :duration (<= 5 ?duration) :condition () :effect ()))");
  EXPECT_EQ(domain.actions.front().duration[0].comparison, Comparison::kGreaterEqual);
}

TEST(DomainParser, ContinuousAndConditionalDurativeEffects) {
  const Domain domain = domain_with(R"(
    (:predicates (on) (lit))
    (:functions (level) (rate))
    (:durative-action fill :parameters () :duration (= ?duration 10)
      :condition (and (at start (on)) (over all (<= (level) 100)))
      :effect (and (increase (level) (* #t (rate)))
                   (when (at start (lit)) (at end (not (lit))))
                   (at end (when (on) (lit))))))");
  const Action& fill = domain.actions.front();
  const Effect& continuous = fill.effect.children[0];
  EXPECT_EQ(continuous.kind, Effect::Kind::kNumeric);
  EXPECT_EQ(continuous.value.args[0].kind, NumericExpr::Kind::kContinuousTime);
  EXPECT_EQ(effect_text(domain, fill),
            "(and (increase (level) (* #t (rate))) (when (at start (lit)) (at end (not (lit)))) "
            "(at end (when (at end (on)) (lit))))");
}

TEST(DomainParser, DerivedPredicates) {
  const Domain domain = domain_with(R"(
    (:requirements :derived-predicates)
    (:predicates (edge ?a ?b) (path ?a ?b))
    (:derived (path ?x ?y) (or (edge ?x ?y) (exists (?z) (and (edge ?x ?z) (path ?z ?y))))))");
  ASSERT_EQ(domain.derived.size(), 1U);
  const DerivedPredicate& rule = domain.derived.front();
  EXPECT_EQ(domain.predicates[rule.predicate.index()].name, "path");
  EXPECT_EQ(rule.num_parameters, 2U);
  EXPECT_EQ(rule.variables.size(), 3U);
  EXPECT_EQ(rule.condition.kind, Condition::Kind::kOr);
}

TEST(DomainParser, CaseInsensitiveNamesCommentsAndWhitespace) {
  const Domain domain = parse_domain_text(
      "; header comment\n(DEFINE\t(Domain MiXeD) ; trailing\n (:PREDICATES (On ?X)) "
      "(:ACTION Flip :Parameters (?Y) :Precondition (ON ?y) :Effect (NOT (on ?Y))))");
  EXPECT_EQ(domain.name, "mixed");
  EXPECT_EQ(domain.predicates[0].name, "on");
  EXPECT_EQ(domain.actions[0].name, "flip");
  EXPECT_EQ(domain.actions[0].effect.kind, Effect::Kind::kDelete);
}

TEST(DomainParser, SectionsInAnyOrderAndQuantifierShadowing) {
  const Domain domain = domain_with(R"(
    (:action a :parameters (?x - t) :precondition (forall (?x - t) (p ?x)) :effect (p ?x))
    (:predicates (p ?x - t))
    (:types t))");
  const Action& a = domain.actions.front();
  // The quantified ?x is a new variable, distinct from the parameter.
  EXPECT_EQ(a.condition.variables[0].index(), 1U);
  EXPECT_EQ(a.condition.children[0].atom.args[0].id, 1U);
  EXPECT_EQ(a.effect.atom.args[0].id, 0U);
}

TEST(DomainParser, VariableOfSupertypeMayFillASubtypeParameter) {
  // Common in IPC files: the precondition narrows the type; objects of other types never match.
  const Domain domain = domain_with(R"(
    (:types truck - vehicle)
    (:predicates (driving ?t - truck))
    (:action a :parameters (?v - vehicle) :precondition (driving ?v) :effect ()))");
  const Action& a = domain.actions.front();
  ASSERT_EQ(a.variables.size(), 1U);
  ASSERT_EQ(a.variables[0].types.size(), 1U);
  EXPECT_EQ(domain.types[a.variables[0].types[0].index()].name, "vehicle");  // kept, not narrowed
  ASSERT_EQ(a.condition.kind, Condition::Kind::kAtom);
  EXPECT_TRUE(a.condition.atom.args[0].is_variable());
  EXPECT_EQ(a.condition.atom.args[0].id, 0U);
  // A constant has its type: one that is only a vehicle cannot fill the truck's place.
  testing::expect_domain_error_at<TypeMismatch>(R"((define (domain d) (:requirements :typing)
    (:types truck - vehicle) (:constants van - vehicle)
    (:predicates (driving ?t - truck))
    (:action a :parameters () :precondition (driving @@van) :effect ())))",
                                      "van");
}

}  // namespace
}  // namespace dartplan::pddl
