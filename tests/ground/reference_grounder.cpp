#include "ground/reference_grounder.hpp"

#include <algorithm>

namespace dartplan::testing {

using ground::NormalEffect;
using ground::NormalLiteral;
using pddl::TimeSpec;

ReferenceGrounder::ReferenceGrounder(const pddl::Domain& domain, const pddl::Problem& problem)
    : domain_(domain), problem_(problem) {
  const ground::Normalizer normalizer(domain, problem);
  for (std::uint32_t a = 0; a < domain.actions.size(); ++a) {
    for (auto& v : normalizer.normalize_action(a)) variants_.push_back(std::move(v));
  }
  for (const pddl::Atom& fact : problem.init_facts) initial_.insert(key(fact, {}));
  for (const pddl::NumericInit& init : problem.init_values) values_[fluent_key(init.fluent, {})] = init.value.exact();
  // Every atom any typed tuple of any action could add or delete, and every timed literal.
  for (const ground::NormalAction& variant : variants_) {
    for_each_tuple(domain.actions[variant.schema], [&](const std::vector<std::uint32_t>& b) { collect_changes(variant, b); });
  }
  for (const pddl::TimedLiteral& til : problem.timed_literals) changeable_.insert(key(til.atom, {}));
}

template <class Visit>
void ReferenceGrounder::for_each_tuple(const pddl::Action& schema, Visit visit) const {
  std::vector<std::uint32_t> binding(schema.num_parameters, 0);
  auto rec = [&](auto& self, std::size_t i) -> void {
    if (i == schema.num_parameters) {
      visit(binding);
      return;
    }
    for (std::uint32_t o = 0; o < problem_.objects.size(); ++o) {
      if (!domain_.has_subtype(problem_.objects[o].types, schema.variables[i].types)) continue;
      binding[i] = o;
      self(self, i + 1);
    }
  };
  rec(rec, 0);
}

void ReferenceGrounder::collect_changes(const ground::NormalAction& variant, const std::vector<std::uint32_t>& binding) {
  for (const ground::EffectGroup& group : variant.effects) {
    for (const NormalEffect& e : group.effects) {
      if (e.kind == NormalEffect::Kind::kNumeric) {
        changing_functions_.insert(packed(e.fluent.function));
      } else {
        changeable_.insert(key(e.atom, binding));
      }
    }
  }
}

bool ReferenceGrounder::never_changes(const pddl::Atom& pattern, const pddl::Action& schema) const {
  std::vector<std::uint32_t> binding(schema.variables.size(), 0);
  std::vector<std::uint32_t> variables;
  for (const pddl::Term& t : pattern.args) {
    if (t.is_variable() && std::find(variables.begin(), variables.end(), t.id) == variables.end()) variables.push_back(t.id);
  }
  bool changes = false;
  auto rec = [&](auto& self, std::size_t i) -> void {
    if (changes) return;
    if (i == variables.size()) {
      changes = changeable_.count(key(pattern, binding)) != 0U;
      return;
    }
    for (std::uint32_t o = 0; o < problem_.objects.size(); ++o) {
      if (!domain_.has_subtype(problem_.objects[o].types, schema.variables[variables[i]].types)) continue;
      binding[variables[i]] = o;
      self(self, i + 1);
    }
  };
  rec(rec, 0);
  return !changes;
}

std::string ReferenceGrounder::key(const pddl::Atom& atom, const std::vector<std::uint32_t>& binding) const {
  std::string k = "(" + domain_.predicates[atom.predicate.index()].name;
  for (const pddl::Term& t : atom.args) k += " " + problem_.objects[t.is_variable() ? binding[t.id] : t.id].name;
  return k + ")";
}

std::string ReferenceGrounder::fluent_key(const pddl::FunctionTerm& f, const std::vector<std::uint32_t>& binding) const {
  std::string k = "(" + domain_.functions[f.function.index()].name;
  for (const pddl::Term& t : f.args) k += " " + problem_.objects[t.is_variable() ? binding[t.id] : t.id].name;
  return k + ")";
}

ReferenceGrounder::Value ReferenceGrounder::value(const pddl::NumericExpr& e, const std::vector<std::uint32_t>& binding,
                                                  const std::optional<Rational>& duration) const {
  using K = pddl::NumericExpr::Kind;
  Value out;
  switch (e.kind) {
    case K::kNumber: out.value = e.number.exact(); return out;
    case K::kFluent: {
      if (changing_functions_.count(packed(e.fluent.function)) != 0U) return {Value::Kind::kChanging, {}};
      const auto it = values_.find(fluent_key(e.fluent, binding));
      if (it == values_.end()) return {Value::Kind::kUndefined, {}};
      out.value = it->second;
      return out;
    }
    case K::kDuration:
      if (!duration) return {Value::Kind::kChanging, {}};
      out.value = *duration;
      return out;
    case K::kTotalTime:
    case K::kContinuousTime: return {Value::Kind::kChanging, {}};
    default: break;
  }
  std::vector<Rational> args;
  bool changing = false;
  for (const pddl::NumericExpr& arg : e.args) {
    const Value v = value(arg, binding, duration);
    if (v.kind == Value::Kind::kUndefined) return v;
    changing = changing || v.kind == Value::Kind::kChanging;
    args.push_back(v.value);
  }
  if (changing) return {Value::Kind::kChanging, {}};
  out.value = args[0];
  switch (e.kind) {
    case K::kNegate: out.value = -args[0]; break;
    case K::kSubtract: out.value = args[0] - args[1]; break;
    case K::kDivide:
      if (args[1].is_zero()) return {Value::Kind::kUndefined, {}};
      out.value = args[0] / args[1];
      break;
    case K::kAdd: for (std::size_t i = 1; i < args.size(); ++i) out.value = out.value + args[i]; break;
    default: for (std::size_t i = 1; i < args.size(); ++i) out.value = out.value * args[i]; break;
  }
  return out;
}

ReferenceGrounder::Truth ReferenceGrounder::truth(const NormalLiteral& l, const std::vector<std::uint32_t>& binding,
                                                  const std::optional<Rational>& duration) const {
  auto as_truth = [](bool b) { return b ? Truth::kTrue : Truth::kFalse; };
  switch (l.kind) {
    case NormalLiteral::Kind::kEquals: {
      auto v = [&](const pddl::Term& t) { return t.is_variable() ? binding[t.id] : t.id; };
      return as_truth((v(l.lhs) == v(l.rhs)) == l.positive);
    }
    case NormalLiteral::Kind::kAtom: {
      const std::string k = key(l.atom, binding);
      if (changeable_.count(k) != 0U) return Truth::kUnknown;
      return as_truth((initial_.count(k) != 0U) == l.positive);
    }
    case NormalLiteral::Kind::kCompare: {
      const Value a = value(l.left, binding, duration);
      const Value b = value(l.right, binding, duration);
      if (a.kind == Value::Kind::kUndefined || b.kind == Value::Kind::kUndefined) return Truth::kFalse;
      if (a.kind == Value::Kind::kChanging || b.kind == Value::Kind::kChanging) return Truth::kUnknown;
      switch (l.comparison) {
        case pddl::Comparison::kLess: return as_truth(a.value < b.value);
        case pddl::Comparison::kLessEqual: return as_truth(a.value <= b.value);
        case pddl::Comparison::kEqual: return as_truth(a.value == b.value);
        case pddl::Comparison::kGreaterEqual: return as_truth(a.value >= b.value);
        case pddl::Comparison::kGreater: return as_truth(a.value > b.value);
      }
    }
  }
  return Truth::kUnknown;
}

std::optional<ReferenceGrounder::Candidate> ReferenceGrounder::make(const ground::NormalAction& variant,
                                                                   const std::vector<std::uint32_t>& binding) {
  const pddl::Action& schema = domain_.actions[variant.schema];
  Candidate c;
  c.name = "(" + schema.name;
  for (const std::uint32_t o : binding) c.name += " " + problem_.objects[o].name;
  c.name += ")";
  c.durative = schema.durative;

  // The start fires when its own conditions can hold; the action can end only if its duration
  // is valid and its other conditions and end effects can hold too.
  std::optional<Rational> duration;
  bool valid_duration = true;
  if (schema.durative) {
    std::optional<Rational> lower, upper;
    for (const pddl::DurationConstraint& d : schema.duration) {
      const Value v = value(d.value, binding, std::nullopt);
      if (v.kind != Value::Kind::kValue) {
        valid_duration = false;
        continue;
      }
      if (d.comparison != pddl::Comparison::kLessEqual && (!lower || *lower < v.value)) lower = v.value;
      if (d.comparison != pddl::Comparison::kGreaterEqual && (!upper || v.value < *upper)) upper = v.value;
    }
    if (upper && *upper <= Rational(0)) valid_duration = false;
    if (lower && upper && *upper < *lower) valid_duration = false;
    if (valid_duration && lower && upper && *lower == *upper) duration = lower;
  }
  c.can_end = valid_duration;

  // Conditions: decided ones filter, changing positive atoms are requirements, and an atom
  // with its negation at one time point is a contradiction.
  std::map<std::pair<int, std::string>, bool> polarity;
  auto condition = [&](const NormalLiteral& l, std::set<std::string>& required) {
    const Truth t = truth(l, binding, duration);
    if (t == Truth::kFalse) return false;
    if (t == Truth::kTrue || l.kind != NormalLiteral::Kind::kAtom) return true;
    const std::string k = key(l.atom, binding);
    const auto [it, inserted] = polarity.try_emplace({static_cast<int>(l.time), k}, l.positive);
    if (!inserted && it->second != l.positive) return false;
    if (l.positive) required.insert(k);
    return true;
  };
  for (const NormalLiteral& l : variant.condition) {
    // A positive atom no instance of which ever changes holds at all times or never: it gates
    // the start like an at-start condition.
    const bool timeless = l.kind == NormalLiteral::Kind::kAtom && l.positive && never_changes(l.atom, schema);
    if (l.time == TimeSpec::kAtStart || timeless) {
      if (!condition(l, c.start_required)) return std::nullopt;
    } else if (!condition(l, c.end_required)) {
      c.can_end = false;
    }
  }
  for (std::size_t g = 0; g < variant.effects.size(); ++g) {
    const ground::EffectGroup& group = variant.effects[g];
    polarity.clear();
    std::set<std::string> required;
    bool possible = true;
    for (const NormalLiteral& l : group.condition) possible = possible && condition(l, required);
    if (!possible) continue;
    Part start_part{true, required, {}, false, false};
    Part end_part{false, required, {}, false, false};
    for (const NormalEffect& e : group.effects) {
      const bool at_end = e.time == TimeSpec::kAtEnd;
      Part& part = at_end ? end_part : start_part;
      if (e.kind == NormalEffect::Kind::kNumeric) {
        if (value(e.value, binding, duration).kind == Value::Kind::kUndefined) {
          if (!at_end) return std::nullopt;
          c.can_end = false;
        }
      } else if (e.kind == NormalEffect::Kind::kAdd) {
        (g == 0 ? (at_end ? c.end_adds : c.start_adds) : part.adds).push_back(key(e.atom, binding));
      }
      if (g == 0) {
        c.unconditional_effects = true;
      } else {
        part.has_effects = true;
      }
    }
    if (g == 0) continue;
    if (start_part.has_effects) c.parts.push_back(start_part);
    if (end_part.has_effects) c.parts.push_back(end_part);
  }
  if (!c.unconditional_effects && c.parts.empty()) return std::nullopt;
  return c;
}

ReferenceGrounding ReferenceGrounder::run() {
  std::vector<Candidate> candidates;
  for (const ground::NormalAction& variant : variants_) {
    for_each_tuple(domain_.actions[variant.schema], [&](const std::vector<std::uint32_t>& b) {
      if (auto c = make(variant, b)) candidates.push_back(std::move(*c));
    });
  }

  ReferenceGrounding result;
  std::map<std::string, std::uint32_t>& level = result.atoms;
  for (const std::string& a : initial_) {
    if (changeable_.count(a) != 0U) level.emplace(a, 0);
  }
  for (const pddl::TimedLiteral& til : problem_.timed_literals) {
    if (til.positive) level.emplace(key(til.atom, {}), 0);
  }
  for (std::uint32_t k = 0;; ++k) {
    auto reached = [&](const std::set<std::string>& required) {
      return std::all_of(required.begin(), required.end(), [&](const std::string& a) {
        const auto it = level.find(a);
        return it != level.end() && it->second <= k;
      });
    };
    std::vector<std::string> added;
    bool changed = false;
    for (Candidate& c : candidates) {
      if (!c.started && reached(c.start_required)) {
        c.started = k;
        changed = true;
        added.insert(added.end(), c.start_adds.begin(), c.start_adds.end());
      }
      if (c.durative && c.can_end && c.started && !c.ended && *c.started < k && reached(c.end_required)) {
        c.ended = k;
        changed = true;
        added.insert(added.end(), c.end_adds.begin(), c.end_adds.end());
      }
      for (Part& part : c.parts) {
        const bool happened = part.start ? c.started.has_value() : c.ended.has_value();
        if (part.fired || !happened || !reached(part.required)) continue;
        part.fired = true;
        changed = true;
        added.insert(added.end(), part.adds.begin(), part.adds.end());
      }
    }
    for (const std::string& a : added) changed = level.emplace(a, k + 1).second || changed;
    if (!changed) break;
  }

  for (const auto& [atom, layer] : level) {
    if (layer == 0) result.supported_atoms.insert(atom);
  }
  for (const Candidate& c : candidates) {
    const bool kept = c.durative ? c.ended.has_value() : c.started.has_value();
    const bool fired_part = std::any_of(c.parts.begin(), c.parts.end(), [](const Part& p) { return p.fired; });
    if (!kept || (!c.unconditional_effects && !fired_part)) continue;
    const ReferenceGrounding::Layers layers{*c.started, c.durative ? *c.ended : *c.started};
    const auto [it, inserted] = result.actions.try_emplace(c.name, layers);
    if (!inserted) {
      it->second.start = std::min(it->second.start, layers.start);
      it->second.end = std::min(it->second.end, layers.end);
    }
    result.supported_atoms.insert(c.start_adds.begin(), c.start_adds.end());
    result.supported_atoms.insert(c.end_adds.begin(), c.end_adds.end());
    for (const Part& p : c.parts) {
      if (p.fired) result.supported_atoms.insert(p.adds.begin(), p.adds.end());
    }
  }
  return result;
}

}  // namespace dartplan::testing
