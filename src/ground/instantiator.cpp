#include "instantiator.hpp"

#include <algorithm>
#include <functional>
#include <stdexcept>

#include "dartplan/pddl/errors.hpp"
#include "term_binding.hpp"

namespace dartplan::ground {

using pddl::TimeSpec;

namespace {

std::string instance_text(const pddl::Action& schema, const pddl::Problem& problem,
                          std::span<const std::uint32_t> binding, std::size_t num_params) {
  std::string text = "(" + schema.name;
  for (std::size_t i = 0; i < num_params; ++i) text += " " + problem.objects[binding[i]].name;
  return text + ")";
}

}  // namespace

// The start of a durative action fires in the relaxation when its at-start conditions can hold,
// whatever the rest; only if its invariant, end conditions, duration and end effects can be
// grounded too is it a whole action that may finish. A start-only instance (its end stage binds
// more parameters, or its end can never happen) fires its start and no more.
std::optional<Draft> Instantiator::instantiate(const JoinPlan& plan, std::span<const std::uint32_t> params,
                                               InstanceMode mode) {
  const bool start_only = mode == InstanceMode::kStartOnly;
  Draft draft;
  GroundAction& action = draft.action;
  action.schema = plan.action->schema;
  action.variant = plan.action->variant;
  action.durative = plan.schema->durative;
  for (const std::uint32_t o : params) action.args.emplace_back(o);
  std::optional<DurationBounds> bounds;
  std::optional<Rational> fixed;
  if (action.durative && !start_only) {
    bounds = duration(plan, params);
    if (bounds && bounds->fixed()) fixed = bounds->lower;
  }

  // The start.
  for (const NormalLiteral& literal : plan.action->condition) {
    if (literal.time == TimeSpec::kAtStart && !fold(literal, params, fixed, draft.start.condition)) return std::nullopt;
  }
  mention(plan, params, TimeSpec::kAtStart, draft.start.condition);
  if (!tidy(draft.start.condition) || !ground_effects(plan, params, fixed, TimeSpec::kAtStart, draft)) return std::nullopt;

  // The rest, where it can be grounded.
  bool whole = !start_only && (!action.durative || bounds.has_value());
  if (whole && action.durative) {
    action.duration = *bounds;
    Conjunction* at_time[] = {nullptr, &action.invariant, &draft.end.condition};
    for (const NormalLiteral& literal : plan.action->condition) {
      if (literal.time == TimeSpec::kAtStart) continue;
      whole = whole && fold(literal, params, fixed, *at_time[static_cast<int>(literal.time)]);
    }
    mention(plan, params, TimeSpec::kOverAll, action.invariant);
    mention(plan, params, TimeSpec::kAtEnd, draft.end.condition);
    whole = whole && tidy(action.invariant) && tidy(draft.end.condition) &&
            ground_effects(plan, params, fixed, TimeSpec::kAtEnd, draft);
  }
  if (!whole && mode == InstanceMode::kAfterStart) return std::nullopt;  // its start fired already, as a start-only draft
  const bool no_effects = draft.start.effects.empty() && draft.end.effects.empty() &&
                          draft.start.conditional.empty() && draft.end.conditional.empty();
  if (no_effects && (whole || !action.durative)) return std::nullopt;  // changes nothing, so no plan needs it
  draft.partial = !whole;
  draft.incomplete = !whole && !start_only;
  draft.start.kind = action.durative ? Happening::Kind::kStart : Happening::Kind::kInstant;
  draft.end.kind = Happening::Kind::kEnd;
  return draft;
}

// The changing atoms the schema's condition mentions at `time` that `out` does not require:
// read all the same (NormalAction::mentioned).
void Instantiator::mention(const JoinPlan& plan, std::span<const std::uint32_t> params, TimeSpec time, Conjunction& out) {
  for (const NormalLiteral& m : plan.action->mentioned) {
    if (m.time != time) continue;
    const std::vector<std::uint32_t> args = bind_terms(m.atom.args, params);
    if (std::find(args.begin(), args.end(), UINT32_MAX) != args.end()) continue;  // bound in a later stage
    if (statics_.is_static(m.atom.predicate) || !statics_.may_change(m.atom.predicate, args)) continue;
    const AtomId atom = intern(m.atom.predicate, args);
    const bool required = std::any_of(out.literals.begin(), out.literals.end(), [&](const Literal& l) { return l.atom == atom; });
    if (!required) out.also_read.push_back(atom);
  }
}

bool Instantiator::fold(const NormalLiteral& literal, std::span<const std::uint32_t> binding,
                                const std::optional<Rational>& duration, Conjunction& out) {
  for (const NormalLiteral& g : literal.guard) {
    Conjunction none;
    if (fold(g, binding, duration, none)) {
      if (!none.empty()) throw std::logic_error("a guard literal did not fold to a constant");
      continue;
    }
    // The guard fails: nothing is required, but a changing atom is still read.
    if (literal.kind == NormalLiteral::Kind::kAtom && !statics_.is_static(literal.atom.predicate)) {
      const std::vector<std::uint32_t> args = bind_terms(literal.atom.args, binding);
      if (statics_.may_change(literal.atom.predicate, args)) out.also_read.push_back(intern(literal.atom.predicate, args));
    }
    return true;
  }
  switch (literal.kind) {
    case NormalLiteral::Kind::kEquals: {
      auto value = [&](const pddl::Term& t) { return t.is_variable() ? binding[t.id] : t.id; };
      return (value(literal.lhs) == value(literal.rhs)) == literal.positive;
    }
    case NormalLiteral::Kind::kAtom: {
      const std::vector<std::uint32_t> args = bind_terms(literal.atom.args, binding);
      if (statics_.is_static(literal.atom.predicate)) {
        return statics_.holds(literal.atom.predicate, args) == literal.positive;
      }
      if (!statics_.may_change(literal.atom.predicate, args)) {
        const auto id = atoms_.find(packed(literal.atom.predicate), args);
        return (id && initial_.contains(*id)) == literal.positive;
      }
      out.literals.push_back({intern(literal.atom.predicate, args), literal.positive});
      return true;
    }
    case NormalLiteral::Kind::kCompare: {
      auto left = expressions_.ground(literal.left, binding, duration);
      auto right = expressions_.ground(literal.right, binding, duration);
      if (!left.expr || !right.expr) return false;  // an undefined value makes the comparison false
      if (left.expr->is_constant() && right.expr->is_constant()) {
        return ExpressionGrounder::compare(literal.comparison, left.expr->constant, right.expr->constant);
      }
      out.numeric.push_back({literal.comparison, std::move(*left.expr), std::move(*right.expr)});
      return true;
    }
  }
  return false;
}

namespace {

bool mentions_duration(const GroundExpr& e) {
  return e.kind == GroundExpr::Kind::kDuration ||
         std::any_of(e.args.begin(), e.args.end(), [](const GroundExpr& arg) { return mentions_duration(arg); });
}

// Plans are timed in thousandths in 64-bit integers (core/time_units.hpp): a duration beyond
// 10^12 s leaves no room for a plan's sums, and a fixed one below half a thousandth would be
// printed as 0.001, which VAL's doubles reject. Both are named, with the constraint's position.
void check_time_range(const pddl::DurationConstraint& constraint, const Rational& v,
                      const std::function<std::string()>& name) {
  const Rational largest(1'000'000'000'000LL);
  if (largest < v) {
    throw pddl::UnsupportedFeature(constraint.loc, "the duration of " + name() + " is " + v.to_decimal(3) +
                                                       ", beyond the planner's time range of 10^12 (plans are timed "
                                                       "in thousandths, in 64-bit integers)");
  }
  if (constraint.comparison == pddl::Comparison::kEqual && Rational(0) < v && v < Rational(1, 2000)) {
    throw pddl::UnsupportedFeature(constraint.loc, "the duration of " + name() + " is " + v.numerator() + "/" +
                                                       v.denominator() +
                                                       ", shorter than half the planner's time unit 0.001");
  }
}

}  // namespace

std::optional<DurationBounds> Instantiator::duration(const JoinPlan& plan,
                                                             std::span<const std::uint32_t> binding) {
  DurationBounds bounds;
  const pddl::Action& schema = *plan.schema;
  auto name = [&] { return instance_text(schema, problem_, binding, plan.num_params); };
  // An action that cannot have a positive duration can never be part of a plan: drop it, and
  // say so once per duration constraint.
  auto drop = [&](const pddl::DurationConstraint& constraint, const std::string& reason, const std::string& detail) {
    const std::string message = "dropped ground actions whose duration " + reason;
    for (GroundingWarning& w : warnings_) {
      if (w.loc.line == constraint.loc.line && w.loc.col == constraint.loc.col && w.loc.file == constraint.loc.file &&
          w.message.starts_with(message)) {
        ++w.count;
        return std::optional<DurationBounds>{};
      }
    }
    warnings_.push_back({constraint.loc, message + ", first " + name() + " (" + detail + ")", 1});
    return std::optional<DurationBounds>{};
  };
  for (const pddl::DurationConstraint& constraint : schema.duration) {
    auto value = expressions_.ground(constraint.value, binding, std::nullopt);
    if (!value.expr) return drop(constraint, "is undefined", value.why_undefined);
    if (mentions_duration(*value.expr)) {
      throw pddl::UnsupportedFeature(constraint.loc, "the duration of " + name() + " refers to ?duration itself");
    }
    if (!value.expr->is_constant()) {
      // On fluents the plan changes: read when the action starts. An end's constraint would need
      // the duration before the state it is read in exists.
      if (constraint.time == pddl::TimeSpec::kAtEnd) {
        throw pddl::UnsupportedFeature(constraint.loc, "the at-end duration constraint of " + name() +
                                                           " depends on fluents the plan changes");
      }
      bounds.by_state.push_back({constraint.comparison, std::move(*value.expr), constraint.loc});
      continue;
    }
    const Rational& v = value.expr->constant;
    check_time_range(constraint, v, name);
    if (constraint.comparison != pddl::Comparison::kLessEqual && (!bounds.lower || *bounds.lower < v)) bounds.lower = v;
    if (constraint.comparison != pddl::Comparison::kGreaterEqual && (!bounds.upper || v < *bounds.upper)) bounds.upper = v;
    if (bounds.upper && *bounds.upper <= Rational(0)) {
      return drop(constraint, "is not positive", "at most " + bounds.upper->to_decimal(3));
    }
    if (bounds.lower && bounds.upper && *bounds.upper < *bounds.lower) {
      return drop(constraint, "has no possible value",
                  "at least " + bounds.lower->to_decimal(3) + ", at most " + bounds.upper->to_decimal(3));
    }
  }
  return bounds;
}

bool Instantiator::tidy(Conjunction& c) {
  std::sort(c.literals.begin(), c.literals.end());
  c.literals.erase(std::unique(c.literals.begin(), c.literals.end()), c.literals.end());
  for (std::size_t i = 1; i < c.literals.size(); ++i) {
    if (c.literals[i].atom == c.literals[i - 1].atom) return false;
  }
  return true;
}

namespace {

// Whether every effect is guarded by its own atom's opposite ((when (blocked ?s ?a) (not
// (blocked ?s ?a))): it changes the atom only where it would change), and every literal guards
// one: then the effect is the same unconditionally.
bool self_guarded(const Conjunction& c, const EffectList& effects) {
  if (!c.numeric.empty() || !effects.numeric.empty()) return false;
  auto guarded = [&](AtomId atom, bool positive) {
    return std::find(c.literals.begin(), c.literals.end(), Literal{atom, positive}) != c.literals.end();
  };
  for (const AtomId a : effects.deletes) {
    if (!guarded(a, true)) return false;
  }
  for (const AtomId a : effects.adds) {
    if (!guarded(a, false)) return false;
  }
  return c.literals.size() == effects.adds.size() + effects.deletes.size();
}

void read_too(const Conjunction& c, Conjunction& into) {
  for (const Literal& l : c.literals) into.also_read.push_back(l.atom);
  into.also_read.insert(into.also_read.end(), c.also_read.begin(), c.also_read.end());
}

}  // namespace

// A conditional effect of happening `own` whose condition makes no difference — the statics
// decided it true (airport's `(forall (?s) (when (is-blocked ?s ..) ..))`), or it is
// self-guarded — becomes a plain effect of `own`, so the searches take the action; what its
// condition mentions is still read, by `own` (and by `start` for an end effect's at-start part).
bool Instantiator::make_plain(ConditionalEffect& c, Happening& own, Happening& start) {
  if (c.effects.empty() || !c.over_all.literals.empty() || !c.over_all.numeric.empty()) return false;
  const bool end = &own != &start;
  Conjunction& now = end ? c.at_end : c.at_start;
  if (end && !c.at_start.empty()) return false;
  if (!now.empty() && !self_guarded(now, c.effects)) return false;
  EffectList& plain = own.effects;
  plain.adds.insert(plain.adds.end(), c.effects.adds.begin(), c.effects.adds.end());
  plain.deletes.insert(plain.deletes.end(), c.effects.deletes.begin(), c.effects.deletes.end());
  read_too(now, own.condition);
  read_too(c.over_all, own.condition);
  if (end) read_too(c.at_start, start.condition);
  return true;
}

// Grounds the effects that happen at `time` (kAtStart: the start, or an instantaneous action's
// only happening; kAtEnd: the end) into the draft. False if one has no value.
bool Instantiator::ground_effects(const JoinPlan& plan, std::span<const std::uint32_t> binding,
                                          const std::optional<Rational>& duration, TimeSpec time, Draft& draft) {
  const std::vector<EffectGroup>& groups = plan.action->effects;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    if (std::none_of(groups[g].effects.begin(), groups[g].effects.end(),
                     [&](const NormalEffect& e) { return e.time == time; })) {
      continue;  // none at this time (and the condition may read parameters not bound yet)
    }
    ConditionalEffect guard;
    Conjunction* at_time[] = {&guard.at_start, &guard.over_all, &guard.at_end};
    bool possible = true;
    for (const NormalLiteral& literal : groups[g].condition) {
      possible = possible && fold(literal, binding, duration, *at_time[static_cast<int>(literal.time)]);
    }
    for (Conjunction* c : at_time) possible = possible && tidy(*c);
    if (!possible) continue;  // a condition that never holds: the effects never happen
    ConditionalEffect at_start = guard;
    ConditionalEffect at_end = std::move(guard);
    for (const NormalEffect& effect : groups[g].effects) {
      if (effect.time != time) continue;
      const bool at_end_time = time == TimeSpec::kAtEnd;
      EffectList& list = g == 0 ? (at_end_time ? draft.end.effects : draft.start.effects)
                                : (at_end_time ? at_end.effects : at_start.effects);
      if (effect.kind == NormalEffect::Kind::kNumeric) {
        auto value = expressions_.ground(effect.value, binding, duration);
        if (!value.expr) return false;  // an update without a value: the action cannot apply
        const FluentId fluent = expressions_.fluent(effect.fluent.function, bind_terms(effect.fluent.args, binding));
        list.numeric.push_back({effect.op, fluent, std::move(*value.expr)});
      } else {
        const AtomId atom = intern(effect.atom.predicate, bind_terms(effect.atom.args, binding));
        (effect.kind == NormalEffect::Kind::kAdd ? list.adds : list.deletes).push_back(atom);
      }
    }
    if (g == 0) continue;
    Happening& own = time == TimeSpec::kAtEnd ? draft.end : draft.start;
    if (time == TimeSpec::kAtEnd ? make_plain(at_end, own, draft.start) : make_plain(at_start, own, own)) continue;
    if (!at_start.effects.empty()) {
      if (!at_start.over_all.empty() || !at_start.at_end.empty()) {
        throw pddl::UnsupportedFeature(groups[g].condition.front().loc,
                                       "an 'at start' effect cannot depend on a condition after the start");
      }
      draft.start.conditional.push_back(std::move(at_start));
    }
    if (!at_end.effects.empty()) draft.end.conditional.push_back(std::move(at_end));
  }
  return true;
}

}  // namespace dartplan::ground
