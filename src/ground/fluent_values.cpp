#include "dartplan/ground/fluent_values.hpp"

#include <algorithm>

#include "dartplan/core/time_units.hpp"
#include "expression_grounder.hpp"

namespace dartplan::ground {

FluentValues initial_fluent_values(const GroundTask& task) {
  FluentValues values;
  values.reserve(task.fluents.size());
  for (const GroundFluent& f : task.fluents) values.push_back(f.initial);
  return values;
}

std::optional<Rational> evaluate(const GroundExpr& e, const FluentValues& values, const std::optional<Rational>& duration) {
  switch (e.kind) {
    case GroundExpr::Kind::kConstant: return e.constant;
    case GroundExpr::Kind::kFluent: return values[e.fluent.index()];
    case GroundExpr::Kind::kDuration: return duration;
    case GroundExpr::Kind::kTotalTime: return std::nullopt;
    default: break;
  }
  // Folded left to right without a vector: the search evaluates this for every state.
  std::optional<Rational> value = evaluate(e.args.front(), values, duration);
  if (!value) return std::nullopt;
  if (e.kind == GroundExpr::Kind::kNegate) return -*value;
  for (std::size_t i = 1; i < e.args.size(); ++i) {
    const std::optional<Rational> next = evaluate(e.args[i], values, duration);
    if (!next) return std::nullopt;
    switch (e.kind) {
      case GroundExpr::Kind::kSubtract: *value = *value - *next; break;
      case GroundExpr::Kind::kDivide:
        if (next->is_zero()) return std::nullopt;
        *value = *value / *next;
        break;
      case GroundExpr::Kind::kAdd: *value = *value + *next; break;
      default: *value = *value * *next; break;
    }
  }
  return value;
}

bool holds(const std::vector<NumericCondition>& conditions, const FluentValues& values,
           const std::optional<Rational>& duration) {
  return std::all_of(conditions.begin(), conditions.end(), [&](const NumericCondition& c) {
    const std::optional<Rational> lhs = evaluate(c.lhs, values, duration);
    const std::optional<Rational> rhs = evaluate(c.rhs, values, duration);
    return lhs && rhs && ExpressionGrounder::compare(c.comparison, *lhs, *rhs);
  });
}

bool apply(const std::vector<NumericEffect>& effects, FluentValues& values, const std::optional<Rational>& duration) {
  // Every amount from the state before the happening, then the updates in order, as the
  // validator applies them.
  std::vector<Rational> amounts;
  amounts.reserve(effects.size());
  for (const NumericEffect& n : effects) {
    std::optional<Rational> by = evaluate(n.value, values, duration);
    if (!by) return false;
    amounts.push_back(std::move(*by));
  }
  FluentValues after = values;
  for (std::size_t i = 0; i < effects.size(); ++i) {
    const Rational& by = amounts[i];
    std::optional<Rational>& v = after[effects[i].fluent.index()];
    if (effects[i].op == pddl::AssignOp::kAssign) {
      v = by;
      continue;
    }
    if (!v) return false;
    switch (effects[i].op) {
      case pddl::AssignOp::kIncrease: v = *v + by; break;
      case pddl::AssignOp::kDecrease: v = *v - by; break;
      case pddl::AssignOp::kScaleUp: v = *v * by; break;
      default:
        if (by.is_zero()) return false;
        v = *v / by;
        break;
    }
  }
  values = std::move(after);
  return true;
}

std::optional<std::int64_t> duration_in_state(const DurationBounds& bounds, std::int64_t static_lower,
                                              std::int64_t static_upper, const FluentValues& values) {
  std::int64_t lower = static_lower;
  std::int64_t upper = static_upper;
  for (const StateDuration& d : bounds.by_state) {
    const std::optional<Rational> v = evaluate(d.value, values);
    if (!v || *v <= Rational(0)) return std::nullopt;
    if (d.comparison == pddl::Comparison::kEqual) {
      const std::int64_t units = std::max<std::int64_t>(1, to_units(*v, Rounding::kNearest).value_or(INT64_MAX / 4));
      lower = std::max(lower, units);
      upper = std::min(upper, units);
    } else if (d.comparison == pddl::Comparison::kGreaterEqual) {
      lower = std::max(lower, to_units(*v, Rounding::kUp).value_or(INT64_MAX / 4));
    } else {
      upper = std::min(upper, to_units(*v, Rounding::kDown).value_or(0));
    }
  }
  if (upper < lower) return std::nullopt;
  return lower;
}

}  // namespace dartplan::ground
