// libFuzzer target for the PDDL front end. Every input is read as a domain and, separately, as
// a problem of a fixed domain. An InputError is the expected answer to bad input; anything
// else escaping (another exception, a crash, a sanitizer report) is a bug.

#include <cstddef>
#include <cstdint>
#include <string>

#include "dartplan/io/diagnostics.hpp"
#include "dartplan/pddl/errors.hpp"
#include "dartplan/pddl/parser.hpp"

namespace {

const dartplan::pddl::Domain& fixed_domain() {
  static const dartplan::pddl::Domain domain = dartplan::pddl::parse_domain_text(R"(
    (define (domain fuzz)
      (:requirements :typing :durative-actions :numeric-fluents :timed-initial-literals)
      (:types a b - object c - a)
      (:constants k - c)
      (:predicates (p ?x - a) (q ?x - object ?y - b) (r))
      (:functions (f ?x - a) (g) (h ?x ?y - object))
      (:durative-action d :parameters (?x - a) :duration (= ?duration (f ?x))
        :condition (at start (p ?x)) :effect (at end (r))))
  )");
  return domain;
}

void parse(const std::string& text) {
  try {
    (void)dartplan::pddl::parse_domain_text(text, "fuzz-domain.pddl");
  } catch (const dartplan::pddl::InputError& error) {
    (void)dartplan::io::format_diagnostic(error);
  }
  try {
    (void)dartplan::pddl::parse_problem_text(fixed_domain(), text, "fuzz-problem.pddl");
  } catch (const dartplan::pddl::InputError& error) {
    (void)dartplan::io::format_diagnostic(error);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  parse(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
