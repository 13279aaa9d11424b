#pragma once

// The frame shared by domain and problem files: `(define (domain NAME) (:section ...) ...)`.

#include <string>
#include <vector>

#include "dartplan/pddl/requirements.hpp"
#include "dartplan/pddl/sexpr.hpp"

namespace dartplan::pddl {

struct Definition {
  std::string name;
  SourceLoc name_loc;
  std::vector<const SExpr*> sections;  // each a list whose head is a keyword
};

// Checks `(define (KIND NAME) ...)` and that every section is a `(:keyword ...)` list.
Definition read_definition(const SExpr& root, const char* kind);

// Reads `(:requirements :flag ...)`; throws UnknownRequirement naming an unknown flag.
void read_requirements(const SExpr& section, Requirements& requirements);

// Throws SyntaxError if a section that may appear once is seen again.
void expect_first(const SExpr*& slot, const SExpr& section);

}  // namespace dartplan::pddl
