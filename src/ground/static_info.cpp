#include "static_info.hpp"

#include "term_binding.hpp"

#include <algorithm>

namespace dartplan::ground {

StaticInfo::StaticInfo(const pddl::Domain& domain, const pddl::Problem& problem,
                       const std::vector<NormalAction>& actions)
    : domain_(domain), problem_(problem), changed_(domain.predicates.size()),
      static_predicate_(domain.predicates.size(), true), static_function_(domain.functions.size(), true) {
  auto changes = [&](const pddl::Atom& atom, const std::vector<pddl::TypedName>* variables) {
    static_predicate_[atom.predicate.index()] = false;
    ChangedPattern pattern;
    for (const pddl::Term& t : atom.args) {
      if (t.is_variable()) {
        pattern.args.push_back({kAnyOf, t.id, &objects_of((*variables)[t.id].types)});
      } else {
        pattern.args.push_back({t.id, 0, nullptr});
      }
    }
    changed_[atom.predicate.index()].push_back(std::move(pattern));
  };
  for (const NormalAction& action : actions) {
    // An action with a parameter no object can fill has no instance, so changes nothing.
    const pddl::Action& schema = domain.actions[action.schema];
    bool instantiable = true;
    for (std::size_t i = 0; i < schema.num_parameters; ++i) {
      const std::vector<bool>& objects = objects_of(schema.variables[i].types);
      instantiable = instantiable && std::find(objects.begin(), objects.end(), true) != objects.end();
    }
    if (!instantiable) continue;
    for (const EffectGroup& group : action.effects) {
      for (const NormalEffect& effect : group.effects) {
        if (effect.kind == NormalEffect::Kind::kNumeric) {
          static_function_[effect.fluent.function.index()] = false;
        } else {
          changes(effect.atom, &schema.variables);
        }
      }
    }
  }
  for (const pddl::TimedLiteral& til : problem.timed_literals) changes(til.atom, nullptr);

  for (const pddl::Atom& fact : problem.init_facts) {
    if (!is_static(fact.predicate)) continue;
    fact_index_.add(facts_.intern(packed(fact.predicate), bind_terms(fact.args, {})));
  }
  for (const pddl::NumericInit& init : problem.init_values) {
    const std::uint32_t id = value_keys_.intern(packed(init.fluent.function), bind_terms(init.fluent.args, {}));
    if (id == values_.size()) {
      values_.push_back(init.value.exact());
    } else {
      values_[id] = init.value.exact();  // the last assignment wins, as in the validator
    }
  }
}

std::optional<Rational> StaticInfo::initial_value(pddl::FunctionId f, std::span<const std::uint32_t> args) const {
  const auto id = value_keys_.find(packed(f), args);
  if (!id) return std::nullopt;
  return values_[*id];
}

const std::vector<bool>& StaticInfo::objects_of(const std::vector<pddl::TypeId>& types) {
  const auto [it, inserted] = objects_by_type_.try_emplace(types);
  if (inserted) {
    it->second.assign(problem_.objects.size(), false);
    for (std::size_t o = 0; o < problem_.objects.size(); ++o) {
      it->second[o] = domain_.has_subtype(problem_.objects[o].types, types);
    }
  }
  return it->second;
}

bool StaticInfo::may_change(pddl::PredicateId p, std::span<const std::uint32_t> args) const {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> bound;  // (variable, object) of the pattern
  for (const ChangedPattern& pattern : changed_[p.index()]) {
    bound.clear();
    bool matches = true;
    for (std::size_t i = 0; i < args.size() && matches; ++i) {
      const ChangedPattern::Arg& arg = pattern.args[i];
      if (arg.object != kAnyOf) {
        matches = arg.object == args[i];
        continue;
      }
      matches = (*arg.objects)[args[i]];
      for (const auto& [variable, object] : bound) {
        if (variable == arg.variable && object != args[i]) matches = false;
      }
      bound.emplace_back(arg.variable, args[i]);
    }
    if (matches) return true;
  }
  return false;
}

// Whether some instance of `atom` is an instance of a changed pattern: the two unify, each
// class of unified variables and constants keeping at least one object of every type in it.
bool StaticInfo::may_change(const pddl::Atom& atom, const std::vector<pddl::TypedName>& variables) const {
  const std::size_t n = problem_.objects.size();
  for (const ChangedPattern& pattern : changed_[atom.predicate.index()]) {
    // Nodes: one per argument position of each side; positions holding the same variable are
    // joined first, then each position of the atom with the same position of the pattern.
    const std::size_t arity = atom.args.size();
    std::vector<std::size_t> parent(2 * arity);
    std::vector<std::vector<bool>> allowed(2 * arity);
    for (std::size_t i = 0; i < 2 * arity; ++i) parent[i] = i;
    auto find = [&](std::size_t x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    auto only = [&](std::uint32_t object) {
      std::vector<bool> set(n, false);
      set[object] = true;
      return set;
    };
    for (std::size_t i = 0; i < arity; ++i) {
      const pddl::Term& t = atom.args[i];
      allowed[i] = t.is_variable() ? objects_of_types(variables[t.id].types) : only(t.id);
      const ChangedPattern::Arg& arg = pattern.args[i];
      allowed[arity + i] = arg.object == kAnyOf ? *arg.objects : only(arg.object);
    }
    auto unite = [&](std::size_t a, std::size_t b) {
      a = find(a);
      b = find(b);
      if (a == b) return;
      for (std::size_t o = 0; o < n; ++o) allowed[a][o] = allowed[a][o] && allowed[b][o];
      parent[b] = a;
    };
    for (std::size_t i = 0; i < arity; ++i) {
      for (std::size_t j = i + 1; j < arity; ++j) {
        if (atom.args[i].is_variable() && atom.args[j].is_variable() && atom.args[i].id == atom.args[j].id) unite(i, j);
        const ChangedPattern::Arg& a = pattern.args[i];
        const ChangedPattern::Arg& b = pattern.args[j];
        if (a.object == kAnyOf && b.object == kAnyOf && a.variable == b.variable) unite(arity + i, arity + j);
      }
      unite(i, arity + i);
    }
    bool satisfiable = true;
    for (std::size_t i = 0; i < 2 * arity && satisfiable; ++i) {
      const std::vector<bool>& set = allowed[find(i)];
      satisfiable = std::find(set.begin(), set.end(), true) != set.end();
    }
    if (satisfiable) return true;
  }
  return false;
}

std::vector<bool> StaticInfo::objects_of_types(const std::vector<pddl::TypeId>& types) const {
  std::vector<bool> set(problem_.objects.size(), false);
  for (std::size_t o = 0; o < set.size(); ++o) set[o] = domain_.has_subtype(problem_.objects[o].types, types);
  return set;
}

std::size_t StaticInfo::num_static_predicates() const {
  return static_cast<std::size_t>(std::count(static_predicate_.begin(), static_predicate_.end(), true));
}

std::size_t StaticInfo::num_static_functions() const {
  return static_cast<std::size_t>(std::count(static_function_.begin(), static_function_.end(), true));
}

}  // namespace dartplan::ground
