#pragma once

#include <string>
#include <vector>

#include "dartplan/pddl/condition.hpp"
#include "dartplan/pddl/domain.hpp"
#include "dartplan/pddl/effect.hpp"
#include "dartplan/pddl/expression.hpp"
#include "dartplan/pddl/term.hpp"

namespace dartplan::io {

// Writes parsed formulas back as canonical PDDL text (lower case, single spaces), resolving
// ids through the tables they index.
class PddlPrinter {
 public:
  PddlPrinter(const pddl::Domain& domain, const std::vector<pddl::TypedName>& objects,
              const std::vector<pddl::TypedName>* variables = nullptr)
      : domain_(domain), objects_(objects), variables_(variables) {}

  std::string term(const pddl::Term& term) const;
  std::string atom(const pddl::Atom& atom) const;
  std::string fluent(const pddl::FunctionTerm& fluent) const;
  std::string numeric(const pddl::NumericExpr& expr) const;
  std::string condition(const pddl::Condition& condition) const;
  std::string effect(const pddl::Effect& effect) const;

 private:
  std::string variable_list(const std::vector<pddl::VariableId>& variables) const;

  const pddl::Domain& domain_;
  const std::vector<pddl::TypedName>& objects_;
  const std::vector<pddl::TypedName>* variables_;
};

}  // namespace dartplan::io
