#include "join_plan.hpp"

namespace dartplan::ground {

using pddl::TimeSpec;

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
  for (const NormalLiteral& g : l.guard) mark_variables(g, marks);
}

void mark_variables(const NormalEffect& e, std::vector<bool>& marks) {
  mark_variables(e.atom.args, marks);
  mark_variables(e.fluent.args, marks);
  mark_variables(e.value, marks);
}

// Which parameters the start stage joins, which the start reads or writes, which the invariant
// and end atoms bind; the start stage's patterns, and the atoms left for an end stage.
struct ParameterUse {
  std::vector<bool> joined, at_start, at_end;
  std::vector<pddl::Atom> end_patterns;
};

ParameterUse use_of_parameters(JoinPlan& plan, const StaticInfo& statics) {
  ParameterUse use{std::vector<bool>(plan.num_params, false), std::vector<bool>(plan.num_params, false),
                   std::vector<bool>(plan.num_params, false), {}};
  for (const NormalLiteral& lit : plan.action->condition) {
    // A guarded literal binds nothing: where its guard fails it is not required.
    const bool joinable = lit.kind == NormalLiteral::Kind::kAtom && lit.positive && lit.guard.empty();
    AtomSource source = AtomSource::kReached;
    if (joinable && statics.is_static(lit.atom.predicate)) {
      source = AtomSource::kStatic;
    } else if (joinable && !statics.may_change(lit.atom, plan.schema->variables)) {
      source = AtomSource::kInitial;
    }
    if (joinable && (source != AtomSource::kReached || lit.time == TimeSpec::kAtStart)) {
      plan.start.patterns.push_back(lit.atom);
      plan.start.sources.push_back(source);
      mark_variables(lit.atom.args, use.joined);
    } else if (joinable) {
      use.end_patterns.push_back(lit.atom);
      mark_variables(lit.atom.args, use.at_end);
    }
    if (lit.time == TimeSpec::kAtStart) mark_variables(lit, use.at_start);
  }
  for (const EffectGroup& group : plan.action->effects) {
    bool starts = false;
    for (const NormalEffect& e : group.effects) {
      if (e.time != TimeSpec::kAtStart) continue;
      starts = true;
      mark_variables(e, use.at_start);
    }
    if (!starts) continue;
    for (const NormalLiteral& lit : group.condition) mark_variables(lit, use.at_start);
  }
  return use;
}

// The end stage: the variant's virtual "started" atom over the start parameters, joined with
// the invariant and end atoms.
JoinStage end_stage(const JoinPlan& plan, std::vector<pddl::Atom> end_patterns) {
  JoinStage end;
  end.second = true;
  pddl::Atom started;
  started.predicate = pddl::PredicateId{plan.started_head};
  for (const std::uint32_t i : plan.start_params) started.args.push_back(pddl::Term::variable(pddl::VariableId{i}));
  end.patterns.push_back(std::move(started));
  std::vector<bool> bound_later(plan.num_params, false);
  mark_variables(end.patterns.front().args, bound_later);
  for (pddl::Atom& atom : end_patterns) {
    mark_variables(atom.args, bound_later);
    end.patterns.push_back(std::move(atom));
  }
  end.sources.assign(end.patterns.size(), AtomSource::kReached);
  for (std::uint32_t i = 0; i < plan.num_params; ++i) {
    if (!bound_later[i]) end.enumerated.push_back(i);
  }
  return end;
}

JoinPlan plan_variant(const pddl::Domain& domain, const pddl::Problem& problem, const NormalAction& variant,
                      std::uint32_t index, const StaticInfo& statics) {
  JoinPlan plan;
  plan.action = &variant;
  plan.schema = &domain.actions[variant.schema];
  plan.index = index;
  plan.num_params = plan.schema->num_parameters;
  plan.started_head = static_cast<std::uint32_t>(domain.predicates.size() + index);
  for (std::size_t i = 0; i < plan.num_params; ++i) {
    std::vector<bool>& allowed = plan.allowed.emplace_back(problem.objects.size(), false);
    for (std::size_t o = 0; o < problem.objects.size(); ++o) {
      allowed[o] = domain.has_subtype(problem.objects[o].types, plan.schema->variables[i].types);
    }
  }
  ParameterUse use = use_of_parameters(plan, statics);
  bool two_stage = false;
  for (std::uint32_t i = 0; i < plan.num_params; ++i) {
    const bool later = plan.schema->durative && !use.joined[i] && !use.at_start[i] && use.at_end[i];
    if (later) {
      two_stage = true;
      continue;
    }
    plan.start_params.push_back(i);
    if (!use.joined[i]) plan.start.enumerated.push_back(i);
  }
  if (two_stage) plan.end = end_stage(plan, std::move(use.end_patterns));
  return plan;
}

}  // namespace

JoinPlans plan_joins(const pddl::Domain& domain, const pddl::Problem& problem, const std::vector<NormalAction>& variants,
                     const StaticInfo& statics) {
  JoinPlans out;
  out.triggers.assign(domain.predicates.size() + variants.size(), {});
  for (std::uint32_t v = 0; v < variants.size(); ++v) {
    JoinPlan& plan = out.plans.emplace_back(plan_variant(domain, problem, variants[v], v, statics));
    for (JoinStage* stage : {&plan.start, plan.end ? &*plan.end : nullptr}) {
      if (stage == nullptr) continue;
      for (std::uint32_t j = 0; j < stage->patterns.size(); ++j) {
        if (stage->sources[j] != AtomSource::kReached) continue;
        const auto head = packed(stage->patterns[j].predicate);
        out.triggers[head].push_back({v, stage->second, static_cast<std::uint32_t>(stage->triggers.size())});
        stage->triggers.push_back(j);
      }
    }
  }
  return out;
}

}  // namespace dartplan::ground
