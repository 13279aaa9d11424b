// Malformed inputs: each must be rejected with the right error type, at the position marked
// "@@" in the text, with a message that says what is wrong.

#include <gtest/gtest.h>

#include "dartplan/pddl/errors.hpp"
#include "dartplan/pddl/parser.hpp"
#include "support/pddl_fixtures.hpp"

namespace dartplan::pddl {
namespace {

using testing::expect_domain_error_at;
using testing::expect_problem_error_at;

// A valid domain prefix; each case appends what breaks it.
const std::string kHead =
    "(define (domain d)\n"
    "  (:requirements :typing :durative-actions :numeric-fluents)\n"
    "  (:types loc truck)\n"
    "  (:constants home - loc)\n"
    "  (:predicates (at ?t - truck ?l - loc) (road ?a ?b - loc))\n"
    "  (:functions (dist ?a ?b - loc))\n";

std::string action(const std::string& precondition, const std::string& effect = "()") {
  return kHead + "  (:action a :parameters (?t - truck ?x ?y - loc)\n    :precondition " + precondition +
         "\n    :effect " + effect + "))";
}

std::string durative(const std::string& duration, const std::string& condition, const std::string& effect) {
  return kHead + "  (:durative-action a :parameters (?t - truck ?x ?y - loc)\n    :duration " + duration +
         "\n    :condition " + condition + "\n    :effect " + effect + "))";
}

// ---- lexical and structural ---------------------------------------------------------------

TEST(Malformed, UnclosedParenthesisAtEndOfFile) {
  expect_domain_error_at<UnexpectedEndOfFile>("(define (domain d)\n  (:predicates (p)@@", "is not closed");
}

TEST(Malformed, ExtraClosingParenthesis) {
  expect_domain_error_at<UnbalancedParenthesis>("(define (domain d) (:predicates (p)))@@)", "unexpected ')'");
}

TEST(Malformed, EmptyFile) {
  expect_domain_error_at<UnexpectedEndOfFile>("; nothing here\n@@", "empty");
}

TEST(Malformed, InvalidCharacter) {
  expect_domain_error_at<SyntaxError>("(define (domain d) (:predicates (p @@{x})))", "unexpected character '{'");
}

TEST(Malformed, NotADefinition) {
  expect_domain_error_at<SyntaxError>("@@(domain d)", "expected '(define (domain NAME) ...)'");
}

TEST(Malformed, ProblemGivenAsDomain) {
  expect_domain_error_at<SyntaxError>("(define (@@problem p) (:domain d))", "this file defines a problem");
}

TEST(Malformed, BadDomainName) {
  expect_domain_error_at<SyntaxError>("(define (domain @@?d))", "expected a domain name");
}

TEST(Malformed, UnknownSection) {
  expect_domain_error_at<SyntaxError>("(define (domain d) @@(:predicate (p)))", "unknown domain section ':predicate'");
}

TEST(Malformed, SectionThatIsNotAList) {
  expect_domain_error_at<SyntaxError>("(define (domain d) @@:typing)", "expected a section");
}

TEST(Malformed, DuplicateSection) {
  expect_domain_error_at<SyntaxError>("(define (domain d) (:predicates (p))\n  @@(:predicates (q)))",
                                      "a second ':predicates' section");
}

// ---- requirements and declarations ----------------------------------------------------------

TEST(Malformed, UnknownRequirement) {
  expect_domain_error_at<UnknownRequirement>("(define (domain d) (:requirements :typing @@:teleportation))",
                                             "unknown requirement ':teleportation'");
}

TEST(Malformed, UndeclaredTypeOfParameter) {
  expect_domain_error_at<UndefinedType>("(define (domain d) (:types loc) (:predicates (at ?x - @@lok)))",
                                        "undefined type 'lok'");
}

TEST(Malformed, UndeclaredTypeInEither) {
  expect_domain_error_at<UndefinedType>("(define (domain d) (:types a) (:constants c - (either a @@b)))",
                                        "undefined type 'b'");
}

TEST(Malformed, TypeCycle) {
  expect_domain_error_at<SyntaxError>("(define (domain d) (:types a - b @@b - a))", "cycle");
}

TEST(Malformed, DashWithoutType) {
  expect_domain_error_at<SyntaxError>("(define (domain d) (:types a @@-))", "expected a type after '-'");
}

TEST(Malformed, DuplicatePredicate) {
  expect_domain_error_at<DuplicateDeclaration>("(define (domain d) (:predicates (p ?x)\n (@@p)))",
                                               "already declared as a predicate");
}

TEST(Malformed, FunctionNamedLikeAPredicate) {
  expect_domain_error_at<DuplicateDeclaration>("(define (domain d) (:predicates (p)) (:functions (@@p)))",
                                               "already declared as a predicate");
}

TEST(Malformed, DuplicateConstant) {
  expect_domain_error_at<DuplicateDeclaration>("(define (domain d) (:constants a b @@a))", "declared twice");
}

TEST(Malformed, PredicateParameterIsNotAVariable) {
  expect_domain_error_at<SyntaxError>("(define (domain d) (:predicates (p @@x)))", "expected a parameter");
}

TEST(Malformed, ObjectFluentsAreNamedAsUnsupported) {
  expect_domain_error_at<UnsupportedFeature>("(define (domain d) (:types t) (:functions (f) - @@t))",
                                             "object fluents");
}

TEST(Malformed, ConstraintsAreNamedAsUnsupported) {
  expect_domain_error_at<UnsupportedFeature>("(define (domain d) @@(:constraints (and)))", "':constraints'");
}

TEST(Malformed, DuplicateAction) {
  expect_domain_error_at<DuplicateDeclaration>(
      "(define (domain d) (:action a :effect ())\n (:action @@a :effect ()))", "action 'a' is declared twice");
}

TEST(Malformed, DuplicateParameter) {
  expect_domain_error_at<DuplicateDeclaration>("(define (domain d) (:action a :parameters (?x @@?x) :effect ()))",
                                               "variable '?x' is declared twice");
}

// ---- formulas -----------------------------------------------------------------------------

TEST(Malformed, UndefinedPredicate) {
  expect_domain_error_at<UndefinedPredicate>(action("(and (at ?t ?x) (@@track-free ?x))"),
                                             "undefined predicate 'track-free'");
}

TEST(Malformed, UndefinedVariable) {
  expect_domain_error_at<UndefinedVariable>(action("(at ?t @@?z)"), "undefined variable '?z'");
}

TEST(Malformed, UndefinedConstant) {
  expect_domain_error_at<UndefinedObject>(action("(road ?x @@depot)"), "undefined object or constant 'depot'");
}

TEST(Malformed, UndefinedFunction) {
  expect_domain_error_at<UndefinedFunction>(action("(> (@@length ?x ?y) 3)"), "undefined function 'length'");
}

TEST(Malformed, PredicateUsedAsFunction) {
  expect_domain_error_at<UndefinedFunction>(action("(> (@@road ?x ?y) 3)"), "'road' is a predicate");
}

TEST(Malformed, TooManyArguments) {
  expect_domain_error_at<ArityMismatch>(action("@@(road ?x ?y ?x)"), "takes 2 arguments but is given 3");
}

TEST(Malformed, TooFewArgumentsToFunction) {
  expect_domain_error_at<ArityMismatch>(action("(> @@(dist ?x) 3)"), "takes 2 arguments but is given 1");
}

TEST(Malformed, VariableOfWrongType) {
  expect_domain_error_at<TypeMismatch>(action("(road ?x @@?t)"), "'?t' of type truck, but loc is expected");
}

TEST(Malformed, ConstantOfWrongType) {
  expect_domain_error_at<TypeMismatch>(action("(at @@home ?x)"), "'home' of type loc, but truck is expected");
}

TEST(Malformed, NotWithTwoArguments) {
  expect_domain_error_at<SyntaxError>(action("(not (at ?t ?x) @@(road ?x ?y))"), "'not' takes 1 argument");
}

TEST(Malformed, AtomThatIsNotAList) {
  expect_domain_error_at<SyntaxError>(action("(and @@ready)"), "expected a condition");
}

TEST(Malformed, NumberWhereTermExpected) {
  expect_domain_error_at<SyntaxError>(action("(road ?x @@3)"), "expected an object or a variable");
}

TEST(Malformed, QuantifierWithoutVariableList) {
  expect_domain_error_at<SyntaxError>(action("(forall @@?x (road ?x ?x))"), "expected a list of variables");
}

TEST(Malformed, DivisionWithThreeOperands) {
  expect_domain_error_at<SyntaxError>(action("(> (/ 1 2 @@3) 0)"), "'/' takes 2 arguments");
}

TEST(Malformed, PreferencesAreNamedAsUnsupported) {
  expect_domain_error_at<UnsupportedFeature>(action("@@(preference p1 (road ?x ?y))"), "preferences");
}

TEST(Malformed, UnknownActionKey) {
  expect_domain_error_at<SyntaxError>(kHead + "  (:action a @@:pre (road home home) :effect ()))",
                                      "unknown key ':pre'");
}

TEST(Malformed, ConditionKeyInInstantaneousAction) {
  expect_domain_error_at<SyntaxError>(kHead + "  (:action a @@:condition () :effect ()))",
                                      "an action has ':precondition'");
}

TEST(Malformed, KeyWithoutValue) {
  expect_domain_error_at<SyntaxError>(kHead + "  (:action a :effect@@))", "':effect' has no value");
}

// ---- durative actions and their timing ----------------------------------------------------

TEST(Malformed, DurationOutsideDurativeAction) {
  expect_domain_error_at<MisplacedConstruct>(action("(> @@?duration 3)"), "only defined inside a durative action");
}

TEST(Malformed, TimeSpecifierInInstantaneousAction) {
  expect_domain_error_at<MisplacedConstruct>(action("@@(at start (road ?x ?y))"), "only allowed in a durative action");
}

TEST(Malformed, UntimedConditionInDurativeAction) {
  expect_domain_error_at<MisplacedConstruct>(durative("(= ?duration 1)", "(and (at start (road ?x ?y)) @@(at ?t ?x))", "()"),
                                             "must stand inside 'at start', 'over all' or 'at end'");
}

TEST(Malformed, UntimedEffectInDurativeAction) {
  expect_domain_error_at<MisplacedConstruct>(durative("(= ?duration 1)", "()", "(and @@(at ?t ?y))"),
                                             "must stand inside 'at start' or 'at end'");
}

TEST(Malformed, OverAllEffect) {
  expect_domain_error_at<MisplacedConstruct>(durative("(= ?duration 1)", "()", "@@(over all (at ?t ?y))"),
                                             "'over all' is not allowed in an effect");
}

TEST(Malformed, NestedTimeSpecifiers) {
  expect_domain_error_at<MisplacedConstruct>(
      durative("(= ?duration 1)", "(at start @@(at end (road ?x ?y)))", "()"), "inside another time specifier");
}

TEST(Malformed, MissingDuration) {
  expect_domain_error_at<SyntaxError>(kHead + "  @@(:durative-action a :parameters () :condition () :effect ()))",
                                      "has no ':duration'");
}

TEST(Malformed, StrictDurationInequality) {
  expect_domain_error_at<SyntaxError>(durative("@@(< ?duration 3)", "()", "()"), "expected a duration constraint");
}

TEST(Malformed, DurationConstraintWithoutDuration) {
  expect_domain_error_at<SyntaxError>(durative("@@(= 3 4)", "()", "()"), "must compare '?duration'");
}

TEST(Malformed, ContinuousTimeInDiscreteEffect) {
  expect_domain_error_at<MisplacedConstruct>(
      durative("(= ?duration 1)", "()", "(at end (increase (dist ?x ?y) (* @@#t 2)))"), "'#t' is only allowed");
}

TEST(Malformed, DeclaringDurationAsParameter) {
  expect_domain_error_at<DuplicateDeclaration>(
      kHead + "  (:durative-action a :parameters (@@?duration) :duration (= ?duration 1) :condition () :effect ()))",
      "'?duration' is the duration");
}

// ---- problems -----------------------------------------------------------------------------

class MalformedProblem : public ::testing::Test {
 protected:
  Domain domain_ = parse_domain_text(kHead + ")");
};

TEST_F(MalformedProblem, DomainNameMismatch) {
  expect_problem_error_at<DomainMismatch>(domain_, "(define (problem p) (:domain @@other) (:goal (and)))",
                                          "the problem is for domain 'other'");
}

TEST_F(MalformedProblem, MissingDomainSection) {
  expect_problem_error_at<SyntaxError>(domain_, "@@(define (problem p) (:goal (and)))", "no '(:domain NAME)'");
}

TEST_F(MalformedProblem, MissingGoal) {
  expect_problem_error_at<SyntaxError>(domain_, "(define (problem p) (:domain d)@@)", "no ':goal'");
}

TEST_F(MalformedProblem, UndeclaredObjectInInit) {
  expect_problem_error_at<UndefinedObject>(domain_,
                                           "(define (problem p) (:domain d) (:objects t - truck)\n"
                                           "  (:init (at t @@nowhere)) (:goal (and)))",
                                           "undefined object or constant 'nowhere'");
}

TEST_F(MalformedProblem, ObjectOfUndeclaredType) {
  expect_problem_error_at<UndefinedType>(domain_, "(define (problem p) (:domain d) (:objects t - @@lorry) (:goal (and)))",
                                         "undefined type 'lorry'");
}

TEST_F(MalformedProblem, ObjectDeclaredTwiceWithTheSameType) {
  expect_problem_error_at<DuplicateDeclaration>(domain_,
                                                "(define (problem p) (:domain d) (:objects t - truck @@t - truck) (:goal (and)))",
                                                "declared twice with the same type");
}

TEST_F(MalformedProblem, ObjectRepeatingADomainConstant) {
  expect_problem_error_at<DuplicateDeclaration>(domain_,
                                                "(define (problem p) (:domain d) (:objects @@home - loc) (:goal (and)))",
                                                "'home' is declared twice");
}

TEST_F(MalformedProblem, VariableInInit) {
  expect_problem_error_at<SyntaxError>(domain_, "(define (problem p) (:domain d) (:init (road home @@?x)) (:goal (and)))",
                                       "variable '?x' in a ground expression");
}

TEST_F(MalformedProblem, WrongTypeInInit) {
  expect_problem_error_at<TypeMismatch>(domain_,
                                        "(define (problem p) (:domain d) (:objects t - truck) (:init (road home @@t)) (:goal (and)))",
                                        "'t' of type truck, but loc is expected");
}

TEST_F(MalformedProblem, NumericValueTwice) {
  expect_problem_error_at<DuplicateDeclaration>(domain_,
                                                "(define (problem p) (:domain d)\n"
                                                "  (:init (= (dist home home) 1) @@(= (dist home home) 2)) (:goal (and)))",
                                                "given a value twice");
}

TEST_F(MalformedProblem, NumericValueNotANumber) {
  expect_problem_error_at<SyntaxError>(domain_, "(define (problem p) (:domain d) (:init (= (dist home home) @@far)) (:goal (and)))",
                                       "expected a number");
}

TEST_F(MalformedProblem, NegativeLiteralInInit) {
  expect_problem_error_at<SyntaxError>(domain_, "(define (problem p) (:domain d) (:init @@(not (road home home))) (:goal (and)))",
                                       "negative literal");
}

TEST_F(MalformedProblem, TimedLiteralBeforeTimeZero) {
  expect_problem_error_at<SyntaxError>(domain_, "(define (problem p) (:domain d) (:init (at @@-1 (road home home))) (:goal (and)))",
                                       "before time 0");
}

TEST_F(MalformedProblem, DurationInGoal) {
  expect_problem_error_at<MisplacedConstruct>(domain_, "(define (problem p) (:domain d) (:goal (> @@?duration 1)))",
                                              "only defined inside a durative action");
}

TEST_F(MalformedProblem, TimedGoal) {
  expect_problem_error_at<MisplacedConstruct>(domain_, "(define (problem p) (:domain d) (:goal @@(at end (road home home))))",
                                              "only allowed in a durative action");
}

TEST_F(MalformedProblem, BadMetricDirection) {
  expect_problem_error_at<SyntaxError>(domain_, "(define (problem p) (:domain d) (:goal (and)) (:metric @@shorten (total-time)))",
                                       "expected 'minimize' or 'maximize'");
}

TEST_F(MalformedProblem, UnknownProblemSection) {
  expect_problem_error_at<SyntaxError>(domain_, "(define (problem p) (:domain d) @@(:goals (and)))",
                                       "unknown problem section ':goals'");
}

TEST_F(MalformedProblem, DomainGivenAsProblem) {
  expect_problem_error_at<SyntaxError>(domain_, "(define (@@domain d))", "this file defines a domain");
}

TEST_F(MalformedProblem, MissingFile) {
  EXPECT_THROW(parse_problem_file(domain_, "/nonexistent/problem.pddl"), FileError);
}

}  // namespace
}  // namespace dartplan::pddl
