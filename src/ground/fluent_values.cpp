#include "dartplan/ground/fluent_values.hpp"

#include <algorithm>

#include "dartplan/core/time_units.hpp"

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

namespace {

bool compare(pddl::Comparison comparison, const Rational& lhs, const Rational& rhs) {
  switch (comparison) {
    case pddl::Comparison::kLess: return lhs < rhs;
    case pddl::Comparison::kLessEqual: return lhs <= rhs;
    case pddl::Comparison::kEqual: return lhs == rhs;
    case pddl::Comparison::kGreaterEqual: return lhs >= rhs;
    case pddl::Comparison::kGreater: return lhs > rhs;
  }
  return false;
}

}  // namespace

bool holds(const std::vector<NumericCondition>& conditions, const FluentValues& values,
           const std::optional<Rational>& duration) {
  return std::all_of(conditions.begin(), conditions.end(), [&](const NumericCondition& c) {
    const std::optional<Rational> lhs = evaluate(c.lhs, values, duration);
    const std::optional<Rational> rhs = evaluate(c.rhs, values, duration);
    return lhs && rhs && compare(c.comparison, *lhs, *rhs);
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

IdVector<HappeningId, std::vector<FluentTouch>> fluent_touches(const GroundTask& task) {
  IdVector<HappeningId, std::vector<FluentTouch>> touches(task.happenings.size());
  auto touch = [&](HappeningId h, FluentId f, std::uint8_t role) { touches[h].push_back({f, role}); };
  auto read_expr = [&](auto& self, HappeningId h, const GroundExpr& e) -> void {
    if (e.kind == GroundExpr::Kind::kFluent) touch(h, e.fluent, kFluentRead);
    for (const GroundExpr& arg : e.args) self(self, h, arg);
  };
  auto reads = [&](HappeningId h, const Conjunction& c) {
    for (const NumericCondition& n : c.numeric) {
      read_expr(read_expr, h, n.lhs);
      read_expr(read_expr, h, n.rhs);
    }
  };
  auto changes = [&](HappeningId h, const EffectList& e) {
    for (const NumericEffect& n : e.numeric) {
      const bool additive = n.op == pddl::AssignOp::kIncrease || n.op == pddl::AssignOp::kDecrease;
      touch(h, n.fluent, additive ? kFluentAdditive : kFluentAssign);
      read_expr(read_expr, h, n.value);
    }
  };
  for (const GroundAction& action : task.actions) {
    for (const StateDuration& d : action.duration.by_state) read_expr(read_expr, action.start, d.value);
    for (const HappeningId h : {action.start, action.end}) {
      const Happening& happening = task.happening(h);
      reads(h, happening.condition);
      reads(h, action.invariant);
      changes(h, happening.effects);
      for (const ConditionalEffect& c : happening.conditional) {
        reads(h, c.at_start);
        reads(h, c.over_all);
        reads(h, c.at_end);
        if (happening.kind == Happening::Kind::kEnd) reads(action.start, c.at_start);
        changes(h, c.effects);
      }
      if (!action.durative) break;
    }
  }
  for (std::vector<FluentTouch>& list : touches) {
    std::sort(list.begin(), list.end(), [](const FluentTouch& a, const FluentTouch& b) { return a.fluent < b.fluent; });
    std::vector<FluentTouch> merged;
    for (const FluentTouch& t : list) {
      if (!merged.empty() && merged.back().fluent == t.fluent) {
        merged.back().roles |= t.roles;
      } else {
        merged.push_back(t);
      }
    }
    list = std::move(merged);
  }
  return touches;
}

}  // namespace dartplan::ground
