#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "dartplan/ground/ground_task.hpp"
#include "dartplan/pddl/expression.hpp"
#include "static_info.hpp"
#include "tuple_table.hpp"

namespace dartplan::ground {

// Grounds numeric expressions under a binding of an action's parameters: static function terms
// become their values, changing ones become fluents (interned here), constant parts are folded.
class ExpressionGrounder {
 public:
  ExpressionGrounder(const pddl::Domain& domain, const pddl::Problem& problem, const StaticInfo& statics)
      : domain_(domain), problem_(problem), statics_(statics) {}

  // A ground expression, or why it has no value ("(distance a b) has no value", "division by
  // zero"). `duration`, when known, replaces ?duration.
  struct Result {
    std::optional<GroundExpr> expr;
    std::string why_undefined;
  };
  Result ground(const pddl::NumericExpr& expr, std::span<const std::uint32_t> binding,
                const std::optional<Rational>& duration) const;

  FluentId fluent(pddl::FunctionId function, std::span<const std::uint32_t> args);
  // "(distance a b)" for a function term under a binding.
  std::string term_text(const pddl::FunctionTerm& term, std::span<const std::uint32_t> binding) const;

  // Every fluent interned so far, by FluentId.
  std::vector<GroundFluent> fluents() const;

  static bool compare(pddl::Comparison comparison, const Rational& lhs, const Rational& rhs);

 private:
  const pddl::Domain& domain_;
  const pddl::Problem& problem_;
  const StaticInfo& statics_;
  mutable TupleTable fluents_;  // interning a fluent does not change what an expression means
};

}  // namespace dartplan::ground
