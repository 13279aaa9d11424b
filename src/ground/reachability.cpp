#include "reachability.hpp"

#include "term_binding.hpp"

#include <algorithm>
#include <tuple>

#include "dartplan/pddl/errors.hpp"


namespace dartplan::ground {

using pddl::TimeSpec;

// The positive atoms one join stage matches, which of them change (and so trigger the stage
// when a new atom of theirs is reached), and the parameters none of them binds, which the stage
// enumerates over their type.
struct ReachabilityGrounder::JoinStage {
  std::vector<pddl::Atom> patterns;
  std::vector<Source> sources;            // by pattern
  std::vector<std::uint32_t> triggers;    // indices into patterns
  std::vector<std::uint32_t> enumerated;  // parameters
  bool second = false;                    // the end stage of a two-stage plan
};

// How one variant is instantiated. Its start stage joins the positive start atoms and every
// positive atom that never changes (static, or untouched by any effect). Parameters that only the invariant and end atoms mention, and that no
// part of the start reads or writes, are left to an end stage: it joins those atoms with the
// virtual atom "the start of this variant is reachable under these start parameters" (head
// started_head), so an action whose conditions are all `over all` is not enumerated blindly.
struct ReachabilityGrounder::Plan {
  const NormalAction* action = nullptr;
  const pddl::Action* schema = nullptr;
  std::uint32_t index = 0;
  std::size_t num_params = 0;
  std::vector<std::vector<bool>> allowed;  // by parameter, by object
  JoinStage start;
  std::optional<JoinStage> end;
  std::vector<std::uint32_t> start_params;  // what the start stage binds, in parameter order
  std::uint32_t started_head = 0;
};

namespace {

std::string instance_text(const pddl::Action& schema, const pddl::Problem& problem,
                          std::span<const std::uint32_t> binding, std::size_t num_params) {
  std::string text = "(" + schema.name;
  for (std::size_t i = 0; i < num_params; ++i) text += " " + problem.objects[binding[i]].name;
  return text + ")";
}

}  // namespace

ReachabilityGrounder::ReachabilityGrounder(const pddl::Domain& domain, const pddl::Problem& problem,
                                           const std::vector<NormalAction>& variants, const StaticInfo& statics)
    : domain_(domain), problem_(problem), variants_(variants), statics_(statics),
      expressions_(domain, problem, statics) {}

ReachabilityGrounder::~ReachabilityGrounder() = default;

std::uint32_t ReachabilityGrounder::intern(std::uint32_t predicate, std::span<const std::uint32_t> args) {
  const std::uint32_t id = atoms_.intern(predicate, args);
  if (id >= level_.size()) {
    level_.push_back(kUndiscovered);
    popped_.push_back(false);
    waiting_.emplace_back();
  }
  return id;
}

AtomId ReachabilityGrounder::atom(pddl::PredicateId predicate, std::span<const std::uint32_t> args) {
  return AtomId{intern(predicate.index(), args)};
}

const RelationIndex& ReachabilityGrounder::relation_of(Source source) const {
  switch (source) {
    case Source::kStatic: return statics_.fact_index();
    case Source::kInitial: return initial_;
    case Source::kReached: break;
  }
  return reached_;
}

namespace {

void mark_variables(const std::vector<pddl::Term>& terms, std::vector<bool>& marks) {
  for (const pddl::Term& t : terms) {
    if (t.is_variable()) marks[t.id] = true;
  }
}

void mark_variables(const pddl::NumericExpr& e, std::vector<bool>& marks) {
  if (e.kind == pddl::NumericExpr::Kind::kFluent) mark_variables(e.fluent.args, marks);
  for (const pddl::NumericExpr& arg : e.args) mark_variables(arg, marks);
}

void mark_variables(const NormalLiteral& l, std::vector<bool>& marks) {
  mark_variables(l.atom.args, marks);
  mark_variables({l.lhs, l.rhs}, marks);
  mark_variables(l.left, marks);
  mark_variables(l.right, marks);
}

void mark_variables(const NormalEffect& e, std::vector<bool>& marks) {
  mark_variables(e.atom.args, marks);
  mark_variables(e.fluent.args, marks);
  mark_variables(e.value, marks);
}

}  // namespace

void ReachabilityGrounder::plan_variants() {
  plans_.resize(variants_.size());
  triggers_.assign(domain_.predicates.size() + variants_.size(), {});
  for (std::uint32_t v = 0; v < variants_.size(); ++v) {
    Plan& plan = plans_[v];
    plan.action = &variants_[v];
    plan.schema = &domain_.actions[plan.action->schema];
    plan.index = v;
    plan.num_params = plan.schema->num_parameters;
    plan.started_head = static_cast<std::uint32_t>(domain_.predicates.size() + v);
    for (std::size_t i = 0; i < plan.num_params; ++i) {
      std::vector<bool>& allowed = plan.allowed.emplace_back(problem_.objects.size(), false);
      for (std::size_t o = 0; o < problem_.objects.size(); ++o) {
        allowed[o] = domain_.has_subtype(problem_.objects[o].types, plan.schema->variables[i].types);
      }
    }

    // Which parameters the start stage binds, which the start reads or writes, which the
    // invariant and end atoms bind.
    std::vector<bool> joined(plan.num_params, false);
    std::vector<bool> at_start(plan.num_params, false);
    std::vector<bool> at_end(plan.num_params, false);
    std::vector<pddl::Atom> end_patterns;
    for (const NormalLiteral& lit : plan.action->condition) {
      const bool joinable = lit.kind == NormalLiteral::Kind::kAtom && lit.positive;
      Source source = Source::kReached;
      if (joinable && statics_.is_static(lit.atom.predicate)) {
        source = Source::kStatic;
      } else if (joinable && !statics_.may_change(lit.atom, plan.schema->variables)) {
        source = Source::kInitial;
      }
      if (joinable && (source != Source::kReached || lit.time == TimeSpec::kAtStart)) {
        plan.start.patterns.push_back(lit.atom);
        plan.start.sources.push_back(source);
        mark_variables(lit.atom.args, joined);
      } else if (joinable) {
        end_patterns.push_back(lit.atom);
        mark_variables(lit.atom.args, at_end);
      }
      if (lit.time == TimeSpec::kAtStart) mark_variables(lit, at_start);
    }
    for (const EffectGroup& group : plan.action->effects) {
      bool starts = false;
      for (const NormalEffect& e : group.effects) {
        if (e.time != TimeSpec::kAtStart) continue;
        starts = true;
        mark_variables(e, at_start);
      }
      if (!starts) continue;
      for (const NormalLiteral& lit : group.condition) mark_variables(lit, at_start);
    }
    bool two_stage = false;
    for (std::uint32_t i = 0; i < plan.num_params; ++i) {
      const bool later = plan.schema->durative && !joined[i] && !at_start[i] && at_end[i];
      if (later) {
        two_stage = true;
        continue;
      }
      plan.start_params.push_back(i);
      if (!joined[i]) plan.start.enumerated.push_back(i);
    }
    if (two_stage) {
      JoinStage& end = plan.end.emplace();
      end.second = true;
      pddl::Atom started;
      started.predicate = pddl::PredicateId{plan.started_head};
      for (const std::uint32_t i : plan.start_params) started.args.push_back(pddl::Term::variable(pddl::VariableId{i}, {}));
      end.patterns.push_back(std::move(started));
      std::vector<bool> bound_later(plan.num_params, false);
      mark_variables(end.patterns.front().args, bound_later);
      for (pddl::Atom& atom : end_patterns) {
        mark_variables(atom.args, bound_later);
        end.patterns.push_back(std::move(atom));
      }
      end.sources.assign(end.patterns.size(), Source::kReached);
      for (std::uint32_t i = 0; i < plan.num_params; ++i) {
        if (!bound_later[i]) end.enumerated.push_back(i);
      }
    }
    for (JoinStage* stage : {&plan.start, plan.end ? &*plan.end : nullptr}) {
      if (stage == nullptr) continue;
      for (std::uint32_t j = 0; j < stage->patterns.size(); ++j) {
        const std::uint32_t head = stage->patterns[j].predicate.index();
        if (stage->sources[j] != Source::kReached) continue;
        triggers_[head].push_back({v, stage->second, static_cast<std::uint32_t>(stage->triggers.size())});
        stage->triggers.push_back(j);
      }
    }
  }
}

void ReachabilityGrounder::run() {
  plan_variants();
  for (const pddl::Atom& fact : problem_.init_facts) {
    if (statics_.is_static(fact.predicate)) continue;
    const std::vector<std::uint32_t> args = bind_terms(fact.args, {});
    const std::uint32_t id = intern(fact.predicate.index(), args);
    // Atoms no effect touches are folded wherever they occur; the task's state leaves them out.
    if (level_[id] == kUndiscovered && statics_.may_change(fact.predicate, args)) initial_atoms_.emplace_back(id);
    initial_.add(id);
    discover(AtomId{id}, 0);
  }
  for (const pddl::TimedLiteral& til : problem_.timed_literals) {
    const std::uint32_t id = intern(til.atom.predicate.index(), bind_terms(til.atom.args, {}));
    if (til.positive) discover(AtomId{id}, 0);
  }
  std::vector<std::uint32_t> binding;
  for (const Plan& plan : plans_) {
    if (!plan.start.triggers.empty()) continue;
    binding.assign(plan.num_params, kUnbound);
    order_.resize(plan.start.patterns.size());
    for (std::uint32_t j = 0; j < order_.size(); ++j) order_[j] = j;
    join(plan, plan.start, order_, 0, binding, 0);
  }
  while (!queue_.empty()) {
    const QueueItem item = queue_.front();
    queue_.pop_front();
    max_layer_ = std::max(max_layer_, item.layer);
    if (item.start_done) {
      Rule& rule = rules_[end_rule_[item.value]];
      if (--rule.missing == 0) fire(rule, item.layer);
    } else {
      on_reached(AtomId{item.value}, item.layer);
    }
  }
}

void ReachabilityGrounder::discover(AtomId atom, std::uint32_t layer) {
  if (level_[atom.index()] != kUndiscovered) return;
  level_[atom.index()] = layer;
  queue_.push_back({atom.index(), false, layer});
}

void ReachabilityGrounder::discover_all(const EffectList& effects, std::uint32_t layer) {
  for (const AtomId a : effects.adds) discover(a, layer);
}

void ReachabilityGrounder::on_reached(AtomId atom, std::uint32_t layer) {
  const std::uint32_t a = atom.index();
  popped_[a] = true;
  reached_.add(a);
  const std::vector<std::uint32_t> rules = std::move(waiting_[a]);
  waiting_[a] = {};
  for (const std::uint32_t r : rules) {
    if (--rules_[r].missing == 0) fire(rules_[r], layer);
  }
  std::vector<std::uint32_t> binding;
  for (const Trigger& trigger : triggers_[atoms_.head(a)]) {
    const Plan& plan = plans_[trigger.plan];
    const JoinStage& stage = trigger.end_stage ? *plan.end : plan.start;
    const std::uint32_t matched = stage.triggers[trigger.index];
    binding.assign(plan.num_params, kUnbound);
    if (!unify(stage.patterns[matched], atoms_.args(a), plan, binding)) continue;
    // Join the stage's other patterns; the matched one goes first in the order.
    order_.clear();
    order_.push_back(matched);
    for (std::uint32_t j = 0; j < stage.patterns.size(); ++j) {
      if (j != matched) order_.push_back(j);
    }
    join(plan, stage, order_, 1, binding, layer);
  }
}

bool ReachabilityGrounder::unify(const pddl::Atom& pattern, std::span<const std::uint32_t> fact, const Plan& plan,
                                 std::vector<std::uint32_t>& binding) const {
  for (std::size_t i = 0; i < fact.size(); ++i) {
    const pddl::Term& term = pattern.args[i];
    if (!term.is_variable()) {
      if (term.id != fact[i]) return false;
    } else if (binding[term.id] == kUnbound) {
      if (!plan.allowed[term.id][fact[i]]) return false;
      binding[term.id] = fact[i];
    } else if (binding[term.id] != fact[i]) {
      return false;
    }
  }
  return true;
}

// Joins the patterns order[k..] in the order that is cheapest at each step: a pattern whose
// arguments are all bound is a membership test (done first, pruning at once); otherwise the
// pattern with the shortest candidate list under the current binding goes next.
void ReachabilityGrounder::join(const Plan& plan, const JoinStage& stage, std::vector<std::uint32_t>& order,
                                std::size_t k, std::vector<std::uint32_t>& binding, std::uint32_t layer) {
  if (k == order.size()) {
    enumerate(plan, stage, 0, binding, layer);
    return;
  }
  std::size_t best = order.size();
  std::span<const std::uint32_t> best_list;
  for (std::size_t i = k; i < order.size(); ++i) {
    const pddl::Atom& pattern = stage.patterns[order[i]];
    const std::uint32_t head = pattern.predicate.index();
    const Source source = stage.sources[order[i]];
    const bool is_static = source == Source::kStatic;
    const RelationIndex& relation = relation_of(source);
    std::optional<std::span<const std::uint32_t>> candidates;
    bool all_bound = true;
    args_.clear();
    for (std::size_t p = 0; p < pattern.args.size(); ++p) {
      const pddl::Term& t = pattern.args[p];
      const std::uint32_t value = t.is_variable() ? binding[t.id] : t.id;
      args_.push_back(value);
      if (value == kUnbound) {
        all_bound = false;
      } else if (!candidates || candidates->size() > 1) {
        const auto list = relation.with_arg(head, p, value);
        if (!candidates || list.size() < candidates->size()) candidates = list;
      }
    }
    if (all_bound) {
      const auto id = (is_static ? statics_.facts() : atoms_).find(head, args_);
      if (!id || !relation.contains(*id)) return;  // this binding fails here
      std::swap(order[k], order[i]);
      join(plan, stage, order, k + 1, binding, layer);
      std::swap(order[k], order[i]);
      return;
    }
    const std::span<const std::uint32_t> list = candidates ? *candidates : relation.with_head(head);
    if (list.empty()) return;
    if (best == order.size() || list.size() < best_list.size()) {
      best = i;
      best_list = list;
    }
  }

  std::swap(order[k], order[best]);
  const pddl::Atom& pattern = stage.patterns[order[k]];
  const TupleTable& table = stage.sources[order[k]] == Source::kStatic ? statics_.facts() : atoms_;
  const std::vector<std::uint32_t> saved = binding;
  for (const std::uint32_t candidate : best_list) {
    if (unify(pattern, table.args(candidate), plan, binding)) join(plan, stage, order, k + 1, binding, layer);
    std::copy(saved.begin(), saved.end(), binding.begin());
  }
  std::swap(order[k], order[best]);
}

void ReachabilityGrounder::enumerate(const Plan& plan, const JoinStage& stage, std::size_t k,
                                     std::vector<std::uint32_t>& binding, std::uint32_t layer) {
  if (k == stage.enumerated.size()) {
    if (stage.second) {
      instantiate(plan, binding, Mode::kAfterStart, layer);
    } else {
      instantiate(plan, binding, plan.end ? Mode::kStartOnly : Mode::kWhole, layer);
    }
    return;
  }
  const std::uint32_t param = stage.enumerated[k];
  const std::vector<bool>& allowed = plan.allowed[param];
  for (std::uint32_t o = 0; o < allowed.size(); ++o) {
    if (!allowed[o]) continue;
    binding[param] = o;
    enumerate(plan, stage, k + 1, binding, layer);
  }
  binding[param] = kUnbound;
}

bool ReachabilityGrounder::fold(const NormalLiteral& literal, std::span<const std::uint32_t> binding,
                                const std::optional<Rational>& duration, Conjunction& out) {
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
        const auto id = atoms_.find(literal.atom.predicate.index(), args);
        return (id && initial_.contains(*id)) == literal.positive;
      }
      out.literals.push_back({AtomId{intern(literal.atom.predicate.index(), args)}, literal.positive});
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

std::optional<DurationBounds> ReachabilityGrounder::duration(const Plan& plan,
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
    if (const pddl::FunctionTerm* fluent = expressions_.first_changing_fluent(constraint.value)) {
      throw pddl::UnsupportedFeature(
          constraint.loc, "the duration of " + name() + " depends on " + expressions_.term_text(*fluent, binding) +
                              ", which effects change; only durations of static functions are supported");
    }
    const auto value = expressions_.ground(constraint.value, binding, std::nullopt);
    if (!value.expr) return drop(constraint, "is undefined", value.why_undefined);
    if (!value.expr->is_constant()) {
      throw pddl::UnsupportedFeature(constraint.loc, "the duration of " + name() + " refers to ?duration itself");
    }
    const Rational& v = value.expr->constant;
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

// Grounds one instance. The start of a durative action fires in the relaxation when its at-start
// conditions can hold, whatever the rest; only if its invariant, end conditions, duration and end
// effects can be grounded too is it a whole action that may finish. A start-only instance (its
// end stage binds more parameters, or its end can never happen) fires its start and no more.
void ReachabilityGrounder::instantiate(const Plan& plan, const std::vector<std::uint32_t>& binding, Mode mode,
                                       std::uint32_t layer) {
  const std::span<const std::uint32_t> params(binding.data(), plan.num_params);
  const std::size_t before = made_.size();
  const bool start_only = mode == Mode::kStartOnly;
  made_.intern(start_only ? static_cast<std::uint32_t>(variants_.size()) + plan.index : plan.index, params);
  if (made_.size() == before) return;  // made already, through another trigger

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
    if (literal.time == TimeSpec::kAtStart && !fold(literal, params, fixed, draft.start.condition)) return;
  }
  if (!tidy(draft.start.condition) || !ground_effects(plan, params, fixed, TimeSpec::kAtStart, draft)) return;

  // The rest, where it can be grounded.
  bool whole = !start_only && (!action.durative || bounds.has_value());
  if (whole && action.durative) {
    action.duration = *bounds;
    Conjunction* at_time[] = {nullptr, &action.invariant, &draft.end.condition};
    for (const NormalLiteral& literal : plan.action->condition) {
      if (literal.time == TimeSpec::kAtStart) continue;
      whole = whole && fold(literal, params, fixed, *at_time[static_cast<int>(literal.time)]);
    }
    whole = whole && tidy(action.invariant) && tidy(draft.end.condition) &&
            ground_effects(plan, params, fixed, TimeSpec::kAtEnd, draft);
  }
  if (!whole && mode == Mode::kAfterStart) return;  // its start fired already, as a start-only draft
  const bool no_effects = draft.start.effects.empty() && draft.end.effects.empty() &&
                          draft.start.conditional.empty() && draft.end.conditional.empty();
  if (no_effects && (whole || !action.durative)) return;  // changes nothing, so no plan needs it
  draft.partial = !whole;
  draft.incomplete = !whole && !start_only;

  draft.start.kind = action.durative ? Happening::Kind::kStart : Happening::Kind::kInstant;
  draft.end.kind = Happening::Kind::kEnd;
  drafts_.push_back(std::move(draft));
  end_rule_.push_back(UINT32_MAX);
  const auto d = static_cast<std::uint32_t>(drafts_.size() - 1);
  if (mode != Mode::kAfterStart) {
    fire_start(plan, d, layer);
    return;
  }
  // The end stage joined the start's virtual atom, so the start fired a layer before that atom.
  std::vector<std::uint32_t> start_args;
  for (const std::uint32_t i : plan.start_params) start_args.push_back(binding[i]);
  const std::uint32_t started = *atoms_.find(plan.started_head, start_args);
  fire_start(plan, d, level_[started] - 1, layer);
}

// Sorts a conjunction's literals and drops repeats; false if it holds an atom and its negation.
bool ReachabilityGrounder::tidy(Conjunction& c) {
  std::sort(c.literals.begin(), c.literals.end());
  c.literals.erase(std::unique(c.literals.begin(), c.literals.end()), c.literals.end());
  for (std::size_t i = 1; i < c.literals.size(); ++i) {
    if (c.literals[i].atom == c.literals[i - 1].atom) return false;
  }
  return true;
}

// Grounds the effects that happen at `time` (kAtStart: the start, or an instantaneous action's
// only happening; kAtEnd: the end) into the draft. False if one has no value.
bool ReachabilityGrounder::ground_effects(const Plan& plan, std::span<const std::uint32_t> binding,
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
        const AtomId atom{intern(effect.atom.predicate.index(), bind_terms(effect.atom.args, binding))};
        (effect.kind == NormalEffect::Kind::kAdd ? list.adds : list.deletes).push_back(atom);
      }
    }
    if (g == 0) continue;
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

// The start of draft `d` fires at `start_layer`. A whole action then waits for its end; a
// start-only draft makes its virtual "started" atom reachable a layer later, for the end stage;
// an action made by the end stage (at `now`) ends at once, its end conditions being reached.
void ReachabilityGrounder::fire_start(const Plan& plan, std::uint32_t d, std::uint32_t start_layer,
                                      std::optional<std::uint32_t> now) {
  Draft& draft = drafts_[d];
  draft.start.layer = start_layer;
  discover_all(draft.start.effects, start_layer + 1);
  draft.start_conditional_reached.assign(draft.start.conditional.size(), false);
  draft.end_conditional_reached.assign(draft.end.conditional.size(), false);
  const std::uint32_t rules_layer = now.value_or(start_layer);
  for (std::uint32_t i = 0; i < draft.start.conditional.size(); ++i) {
    const ConditionalEffect& c = draft.start.conditional[i];
    add_rule({Rule::Kind::kStartConditional, d, i, 0}, {&c.at_start}, false, rules_layer);
  }
  if (!draft.action.durative) return;
  if (draft.partial) {
    std::vector<std::uint32_t> start_args;
    for (const std::uint32_t i : plan.start_params) start_args.push_back(draft.action.args[i].index());
    discover(AtomId{intern(plan.started_head, start_args)}, start_layer + 1);
    return;
  }
  add_rule({Rule::Kind::kEnd, d, 0, 0}, {&draft.action.invariant, &draft.end.condition}, !now, rules_layer);
  if (!now) queue_.push_back({d, true, start_layer + 1});
}

void ReachabilityGrounder::add_rule(Rule rule, const std::vector<const Conjunction*>& requirements,
                                    bool needs_start, std::uint32_t layer) {
  const auto id = static_cast<std::uint32_t>(rules_.size());
  rule.missing = needs_start ? 1 : 0;
  for (const Conjunction* conjunction : requirements) {
    for (const Literal& literal : conjunction->literals) {
      const std::uint32_t a = literal.atom.index();
      if (!literal.positive || popped_[a]) continue;
      std::vector<std::uint32_t>& waiting = waiting_[a];
      if (!waiting.empty() && waiting.back() == id) continue;  // listed twice
      waiting.push_back(id);
      ++rule.missing;
    }
  }
  rules_.push_back(rule);
  if (rule.kind == Rule::Kind::kEnd) end_rule_[rule.draft] = id;
  if (rule.missing == 0) fire(rule, layer);
}

void ReachabilityGrounder::fire(Rule rule, std::uint32_t layer) {
  Draft& draft = drafts_[rule.draft];
  switch (rule.kind) {
    case Rule::Kind::kEnd:
      draft.end_reached = true;
      draft.end.layer = layer;
      discover_all(draft.end.effects, layer + 1);
      for (std::uint32_t i = 0; i < draft.end.conditional.size(); ++i) {
        const ConditionalEffect& c = draft.end.conditional[i];
        add_rule({Rule::Kind::kEndConditional, rule.draft, i, 0}, {&c.at_start, &c.over_all, &c.at_end}, false,
                 layer);
      }
      return;
    case Rule::Kind::kStartConditional:
      draft.start_conditional_reached[rule.conditional] = true;
      discover_all(draft.start.conditional[rule.conditional].effects, layer + 1);
      return;
    case Rule::Kind::kEndConditional:
      draft.end_conditional_reached[rule.conditional] = true;
      discover_all(draft.end.conditional[rule.conditional].effects, layer + 1);
      return;
  }
}

}  // namespace dartplan::ground
