#include "reachability.hpp"

#include <algorithm>
#include <tuple>

#include "term_binding.hpp"

namespace dartplan::ground {

ReachabilityGrounder::ReachabilityGrounder(const pddl::Domain& domain, const pddl::Problem& problem,
                                           const std::vector<NormalAction>& variants, const StaticInfo& statics)
    : problem_(problem), variants_(variants), statics_(statics), joins_(plan_joins(domain, problem, variants, statics)),
      instantiator_(domain, problem, statics, atoms_, initial_) {}

std::uint32_t ReachabilityGrounder::intern(std::uint32_t predicate, std::span<const std::uint32_t> args) {
  const std::uint32_t id = atoms_.intern(predicate, args);
  grow();
  return id;
}

void ReachabilityGrounder::grow() {
  level_.resize(atoms_.size(), kUndiscovered);
  popped_.resize(atoms_.size(), false);
  waiting_.resize(atoms_.size());
}

AtomId ReachabilityGrounder::atom(pddl::PredicateId predicate, std::span<const std::uint32_t> args) {
  return AtomId{intern(packed(predicate), args)};
}

const RelationIndex& ReachabilityGrounder::relation_of(AtomSource source) const {
  switch (source) {
    case AtomSource::kStatic: return statics_.fact_index();
    case AtomSource::kInitial: return initial_;
    case AtomSource::kReached: break;
  }
  return reached_;
}

void ReachabilityGrounder::seed_initial_state() {
  for (const pddl::Atom& fact : problem_.init_facts) {
    if (statics_.is_static(fact.predicate)) continue;
    const std::vector<std::uint32_t> args = bind_terms(fact.args, {});
    const std::uint32_t id = intern(packed(fact.predicate), args);
    // Atoms no effect touches are folded wherever they occur; the task's state leaves them out.
    if (level_[id] == kUndiscovered && statics_.may_change(fact.predicate, args)) initial_atoms_.emplace_back(id);
    initial_.add(id);
    discover(AtomId{id}, 0);
  }
  for (const pddl::TimedLiteral& til : problem_.timed_literals) {
    const std::uint32_t id = intern(packed(til.atom.predicate), bind_terms(til.atom.args, {}));
    if (til.positive) discover(AtomId{id}, 0);
  }
}

void ReachabilityGrounder::run() {
  seed_initial_state();
  std::vector<std::uint32_t> binding;
  for (const JoinPlan& plan : joins_.plans) {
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
  queue_.push_back({packed(atom), false, layer});
}

void ReachabilityGrounder::discover_all(const EffectList& effects, std::uint32_t layer) {
  for (const AtomId a : effects.adds) discover(a, layer);
}

void ReachabilityGrounder::on_reached(AtomId atom, std::uint32_t layer) {
  const auto a = packed(atom);
  popped_[a] = true;
  reached_.add(a);
  const std::vector<std::uint32_t> rules = std::move(waiting_[a]);
  waiting_[a] = {};
  for (const std::uint32_t r : rules) {
    if (--rules_[r].missing == 0) fire(rules_[r], layer);
  }
  std::vector<std::uint32_t> binding;
  for (const JoinTrigger& trigger : joins_.triggers[atoms_.head(a)]) {
    const JoinPlan& plan = joins_.plans[trigger.plan];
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

bool ReachabilityGrounder::unify(const pddl::Atom& pattern, std::span<const std::uint32_t> fact, const JoinPlan& plan,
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
void ReachabilityGrounder::join(const JoinPlan& plan, const JoinStage& stage, std::vector<std::uint32_t>& order,
                                std::size_t k, std::vector<std::uint32_t>& binding, std::uint32_t layer) {
  if (k == order.size()) {
    enumerate(plan, stage, 0, binding, layer);
    return;
  }
  std::size_t best = order.size();
  std::span<const std::uint32_t> best_list;
  for (std::size_t i = k; i < order.size(); ++i) {
    const pddl::Atom& pattern = stage.patterns[order[i]];
    const std::uint32_t head = packed(pattern.predicate);
    const AtomSource source = stage.sources[order[i]];
    const bool is_static = source == AtomSource::kStatic;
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
  const TupleTable& table = stage.sources[order[k]] == AtomSource::kStatic ? statics_.facts() : atoms_;
  const std::vector<std::uint32_t> saved = binding;
  for (const std::uint32_t candidate : best_list) {
    if (unify(pattern, table.args(candidate), plan, binding)) join(plan, stage, order, k + 1, binding, layer);
    std::copy(saved.begin(), saved.end(), binding.begin());
  }
  std::swap(order[k], order[best]);
}

void ReachabilityGrounder::enumerate(const JoinPlan& plan, const JoinStage& stage, std::size_t k,
                                     std::vector<std::uint32_t>& binding, std::uint32_t layer) {
  if (k == stage.enumerated.size()) {
    if (stage.second) {
      instantiate(plan, binding, InstanceMode::kAfterStart, layer);
    } else {
      instantiate(plan, binding, plan.end ? InstanceMode::kStartOnly : InstanceMode::kWhole, layer);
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

// Makes an instance once (another trigger may reach it again), and fires its start.
void ReachabilityGrounder::instantiate(const JoinPlan& plan, const std::vector<std::uint32_t>& binding, InstanceMode mode,
                                       std::uint32_t layer) {
  const std::span<const std::uint32_t> params(binding.data(), plan.num_params);
  const std::size_t before = made_.size();
  const bool start_only = mode == InstanceMode::kStartOnly;
  made_.intern(start_only ? static_cast<std::uint32_t>(variants_.size()) + plan.index : plan.index, params);
  if (made_.size() == before) return;  // made already, through another trigger
  std::optional<Draft> draft = instantiator_.instantiate(plan, params, mode);
  grow();
  if (!draft) return;
  drafts_.push_back(std::move(*draft));
  end_rule_.push_back(UINT32_MAX);
  const auto d = static_cast<std::uint32_t>(drafts_.size() - 1);
  if (mode != InstanceMode::kAfterStart) {
    fire_start(plan, d, layer);
    return;
  }
  // The end stage joined the start's virtual atom, so the start fired a layer before that atom.
  std::vector<std::uint32_t> start_args;
  for (const std::uint32_t i : plan.start_params) start_args.push_back(binding[i]);
  const std::uint32_t started = *atoms_.find(plan.started_head, start_args);
  fire_start(plan, d, level_[started] - 1, layer);
}

// The start of draft `d` fires at `start_layer`. A whole action then waits for its end; a
// start-only draft makes its virtual "started" atom reachable a layer later, for the end stage;
// an action made by the end stage (at `now`) ends at once, its end conditions being reached.
void ReachabilityGrounder::fire_start(const JoinPlan& plan, std::uint32_t d, std::uint32_t start_layer,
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
    for (const std::uint32_t i : plan.start_params) start_args.push_back(packed(draft.action.args[i]));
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
      const std::uint32_t a = packed(literal.atom);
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
