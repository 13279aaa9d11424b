#include "expression_grounder.hpp"

#include "term_binding.hpp"

#include "dartplan/pddl/problem.hpp"

namespace dartplan::ground {

using Kind = pddl::NumericExpr::Kind;

namespace {

GroundExpr constant(Rational value) {
  GroundExpr e;
  e.constant = std::move(value);
  return e;
}

}  // namespace

bool ExpressionGrounder::compare(pddl::Comparison comparison, const Rational& lhs, const Rational& rhs) {
  switch (comparison) {
    case pddl::Comparison::kLess: return lhs < rhs;
    case pddl::Comparison::kLessEqual: return lhs <= rhs;
    case pddl::Comparison::kEqual: return lhs == rhs;
    case pddl::Comparison::kGreaterEqual: return lhs >= rhs;
    case pddl::Comparison::kGreater: return lhs > rhs;
  }
  return false;
}

FluentId ExpressionGrounder::fluent(pddl::FunctionId function, std::span<const std::uint32_t> args) {
  return FluentId{fluents_.intern(packed(function), args)};
}

std::vector<GroundFluent> ExpressionGrounder::fluents() const {
  std::vector<GroundFluent> out(fluents_.size());
  for (std::uint32_t id = 0; id < fluents_.size(); ++id) {
    out[id].function = pddl::FunctionId{fluents_.head(id)};
    const auto args = fluents_.args(id);
    for (const std::uint32_t a : args) out[id].args.emplace_back(a);
    out[id].initial = statics_.initial_value(out[id].function, args);
  }
  return out;
}

std::string ExpressionGrounder::term_text(const pddl::FunctionTerm& term, std::span<const std::uint32_t> binding) const {
  std::string text = "(" + domain_.functions[term.function.index()].name;
  for (const std::uint32_t o : bind_terms(term.args, binding)) {
    text += " ";
    text += problem_.objects[o].name;
  }
  return text + ")";
}

ExpressionGrounder::Result ExpressionGrounder::ground(const pddl::NumericExpr& expr,
                                                      std::span<const std::uint32_t> binding,
                                                      const std::optional<Rational>& duration) const {
  switch (expr.kind) {
    case Kind::kNumber: return {constant(expr.number.exact()), {}};
    case Kind::kFluent: {
      const std::vector<std::uint32_t> args = bind_terms(expr.fluent.args, binding);
      if (statics_.is_static(expr.fluent.function)) {
        auto value = statics_.initial_value(expr.fluent.function, args);
        if (!value) return {std::nullopt, term_text(expr.fluent, binding) + " has no value"};
        return {constant(std::move(*value)), {}};
      }
      GroundExpr e;
      e.kind = GroundExpr::Kind::kFluent;
      e.fluent = FluentId{fluents_.intern(packed(expr.fluent.function), args)};
      return {std::move(e), {}};
    }
    case Kind::kDuration: {
      if (duration) return {constant(*duration), {}};
      GroundExpr e;
      e.kind = GroundExpr::Kind::kDuration;
      return {std::move(e), {}};
    }
    case Kind::kTotalTime: {
      GroundExpr e;
      e.kind = GroundExpr::Kind::kTotalTime;
      return {std::move(e), {}};
    }
    case Kind::kContinuousTime:
      return {std::nullopt, "#t is not supported"};  // rejected by the normaliser already
    default: break;
  }

  GroundExpr e;
  bool all_constant = true;
  for (const pddl::NumericExpr& arg : expr.args) {
    Result part = ground(arg, binding, duration);
    if (!part.expr) return part;
    all_constant = all_constant && part.expr->is_constant();
    e.args.push_back(std::move(*part.expr));
  }
  switch (expr.kind) {
    case Kind::kAdd: e.kind = GroundExpr::Kind::kAdd; break;
    case Kind::kSubtract: e.kind = GroundExpr::Kind::kSubtract; break;
    case Kind::kMultiply: e.kind = GroundExpr::Kind::kMultiply; break;
    case Kind::kDivide: e.kind = GroundExpr::Kind::kDivide; break;
    default: e.kind = GroundExpr::Kind::kNegate; break;
  }
  if (!all_constant) return {std::move(e), {}};

  Rational value = e.args.front().constant;
  switch (e.kind) {
    case GroundExpr::Kind::kNegate: value = -value; break;
    case GroundExpr::Kind::kSubtract: value = value - e.args[1].constant; break;
    case GroundExpr::Kind::kDivide:
      if (e.args[1].constant.is_zero()) return {std::nullopt, "divides by zero"};
      value = value / e.args[1].constant;
      break;
    case GroundExpr::Kind::kAdd:
      for (std::size_t i = 1; i < e.args.size(); ++i) value = value + e.args[i].constant;
      break;
    default:
      for (std::size_t i = 1; i < e.args.size(); ++i) value = value * e.args[i].constant;
      break;
  }
  return {constant(std::move(value)), {}};
}

}  // namespace dartplan::ground
