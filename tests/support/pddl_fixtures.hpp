#pragma once

// Helpers for tests that parse inline PDDL and look at what came out.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "dartplan/io/pddl_printer.hpp"
#include "dartplan/pddl/errors.hpp"
#include "dartplan/pddl/parser.hpp"

namespace dartplan::testing {

// ../shared beside the project, or "" when this checkout has none.
inline std::string shared_dir() {
  const std::filesystem::path dir = DARTPLAN_SHARED_DIR;
  return std::filesystem::is_directory(dir) ? dir.string() : std::string();
}

inline std::string source_dir() { return DARTPLAN_SOURCE_DIR; }

// A small typed domain to hang problems and formulas on.
inline const char* kLogisticsDomain = R"(
(define (domain logistics)
  (:requirements :typing :durative-actions :numeric-fluents :negative-preconditions
                 :equality :adl :timed-initial-literals)
  (:types truck plane - vehicle vehicle package - locatable location city)
  (:constants hub - location)
  (:predicates (at ?x - locatable ?l - location) (in ?p - package ?v - vehicle)
               (link ?a ?b - location) (in-city ?l - location ?c - city) (ready))
  (:functions (distance ?a ?b - location) (speed ?v - vehicle) (fuel ?v - vehicle) (total-cost))
  (:durative-action drive
    :parameters (?t - truck ?from ?to - location)
    :duration (= ?duration (/ (distance ?from ?to) (speed ?t)))
    :condition (and (at start (at ?t ?from)) (over all (link ?from ?to)))
    :effect (and (at start (not (at ?t ?from))) (at end (at ?t ?to))
                 (at end (decrease (fuel ?t) (distance ?from ?to)))))
  (:action load
    :parameters (?p - package ?v - vehicle ?l - location)
    :precondition (and (at ?p ?l) (at ?v ?l))
    :effect (and (not (at ?p ?l)) (in ?p ?v) (increase (total-cost) 1))))
)";

// Runs `parse`, expecting an error of type E at line:col whose message contains `gist`.
template <class E, class Parse>
void expect_error(Parse parse, std::uint32_t line, std::uint32_t col, const std::string& gist) {
  try {
    parse();
    ADD_FAILURE() << "expected an error containing '" << gist << "', but the input parsed";
  } catch (const E& error) {
    EXPECT_EQ(error.line(), line) << error.what();
    EXPECT_EQ(error.col(), col) << error.what();
    EXPECT_NE(error.message().find(gist), std::string::npos) << error.what();
  } catch (const pddl::InputError& error) {
    ADD_FAILURE() << "wrong error type: " << error.what();
  }
}

template <class E>
void expect_domain_error(const std::string& text, std::uint32_t line, std::uint32_t col,
                         const std::string& gist) {
  expect_error<E>([&] { (void)pddl::parse_domain_text(text); }, line, col, gist);
}

template <class E>
void expect_problem_error(const pddl::Domain& domain, const std::string& text, std::uint32_t line,
                          std::uint32_t col, const std::string& gist) {
  expect_error<E>([&] { (void)pddl::parse_problem_text(domain, text); }, line, col, gist);
}

// The canonical text of an action's condition and effect.
inline std::string condition_text(const pddl::Domain& domain, const pddl::Action& action) {
  return io::PddlPrinter(domain, domain.constants, &action.variables).condition(action.condition);
}
inline std::string effect_text(const pddl::Domain& domain, const pddl::Action& action) {
  return io::PddlPrinter(domain, domain.constants, &action.variables).effect(action.effect);
}

inline const pddl::Action& action_named(const pddl::Domain& domain, const std::string& name) {
  for (const pddl::Action& action : domain.actions) {
    if (action.name == name) return action;
  }
  throw std::runtime_error("no action " + name);
}

}  // namespace dartplan::testing

namespace dartplan::testing {

// Text with one "@@" marking where an error is expected: the text without the marker, and the
// marker's 1-based line and column.
struct Marked {
  std::string text;
  std::uint32_t line = 1;
  std::uint32_t col = 1;
};

inline Marked marked(const std::string& with_marker) {
  const auto at = with_marker.find("@@");
  if (at == std::string::npos) throw std::runtime_error("no @@ marker in test input");
  Marked result;
  result.text = with_marker.substr(0, at) + with_marker.substr(at + 2);
  for (std::size_t i = 0; i < at; ++i) {
    if (with_marker[i] == '\n') {
      ++result.line;
      result.col = 1;
    } else {
      ++result.col;
    }
  }
  return result;
}

template <class E>
void expect_domain_error_at(const std::string& with_marker, const std::string& gist) {
  const Marked m = marked(with_marker);
  expect_domain_error<E>(m.text, m.line, m.col, gist);
}

template <class E>
void expect_problem_error_at(const pddl::Domain& domain, const std::string& with_marker,
                             const std::string& gist) {
  const Marked m = marked(with_marker);
  expect_problem_error<E>(domain, m.text, m.line, m.col, gist);
}

}  // namespace dartplan::testing
