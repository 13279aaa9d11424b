#include "dartplan/ground/normalizer.hpp"

#include <functional>
#include <string>

#include "dartplan/pddl/errors.hpp"

namespace dartplan::ground {

using pddl::Condition;
using pddl::Effect;
using pddl::TimeSpec;

// What a formula's variables refer to, and where it stands.
struct Normalizer::Scope {
  const std::vector<pddl::TypedName>& variables;
  bool durative;
};

namespace {

const std::vector<NormalConjunction> kTrue{NormalConjunction{}};
const std::vector<NormalConjunction> kFalse{};

void mark_written(const Effect& e, std::vector<bool>& changed) {
  if (e.kind == Effect::Kind::kAdd || e.kind == Effect::Kind::kDelete) changed[e.atom.predicate.index()] = true;
  for (const Effect& child : e.children) mark_written(child, changed);
}

}  // namespace

Normalizer::Normalizer(const pddl::Domain& domain, const pddl::Problem& problem)
    : domain_(domain), problem_(problem), changed_predicates_(domain.predicates.size(), false) {
  if (!domain.derived.empty()) {
    throw pddl::UnsupportedFeature(domain.derived.front().loc,
                                   "derived predicates (:derived) are not supported by the grounder");
  }
  for (const pddl::Action& action : domain.actions) mark_written(action.effect, changed_predicates_);
  for (const pddl::TimedLiteral& til : problem.timed_literals) changed_predicates_[til.atom.predicate.index()] = true;
}

bool Normalizer::is_static(const NormalLiteral& literal) const {
  return literal.kind == NormalLiteral::Kind::kEquals ||
         (literal.kind == NormalLiteral::Kind::kAtom && !changed_predicates_[literal.atom.predicate.index()]);
}

// Binds `variables` to every tuple of objects of their types in turn and calls `visit`, until it
// returns false; false then. The variables are unbound again afterwards.
bool Normalizer::for_each_binding(const std::vector<pddl::VariableId>& variables, const Scope& scope, Substitution& subst,
                                  const std::function<bool()>& visit) const {
  auto expand = [&](auto& self, std::size_t i) -> bool {
    if (i == variables.size()) return visit();
    const pddl::VariableId v = variables[i];
    bool go_on = true;
    for (const pddl::ObjectId o : objects_of(scope.variables[v.index()].types)) {
      subst[v.index()] = packed(o);
      go_on = self(self, i + 1);
      if (!go_on) break;
    }
    subst[v.index()] = kUnbound;
    return go_on;
  };
  return expand(expand, 0);
}

// The atoms of changing predicates `c` mentions, quantifiers expanded, at their times.
void Normalizer::mentions(const Condition& c, TimeSpec time, const Scope& scope, Substitution& subst,
                          std::vector<NormalLiteral>& out) const {
  switch (c.kind) {
    case Condition::Kind::kAtom:
      if (changed_predicates_[c.atom.predicate.index()]) {
        NormalLiteral literal;
        literal.time = time;
        literal.atom = substitute(c.atom, subst);
        literal.loc = c.loc;
        out.push_back(std::move(literal));
      }
      return;
    case Condition::Kind::kTimed:
      mentions(c.children.front(), c.time, scope, subst, out);
      return;
    case Condition::Kind::kExists:
    case Condition::Kind::kForall:
      for_each_binding(c.variables, scope, subst, [&] {
        mentions(c.children.front(), time, scope, subst, out);
        return true;
      });
      return;
    default:
      for (const Condition& child : c.children) mentions(child, time, scope, subst, out);
  }
}

// `(imply a b)` with `a` a conjunction of static literals and `b` a conjunction: b's literals
// guarded by a, one conjunct instead of the two variants (not a) and b. Airport's "no other
// segment this one blocks is occupied" over all segments is 2^n variants otherwise, of which
// the statics leave one. nullopt where the implication is not of that form.
std::optional<Normalizer::Dnf> Normalizer::guarded_implication(const Condition& c, TimeSpec time, const Scope& scope,
                                                              Substitution& subst) const {
  const Dnf antecedent = condition(c.children[0], false, time, scope, subst);
  if (antecedent.empty()) return kTrue;  // never holds: nothing is required
  if (antecedent.size() != 1) return std::nullopt;
  for (const NormalLiteral& l : antecedent.front()) {
    if (!is_static(l) || !l.guard.empty()) return std::nullopt;
  }
  Dnf consequent = condition(c.children[1], false, time, scope, subst);
  if (consequent.size() != 1) return std::nullopt;
  for (NormalLiteral& l : consequent.front()) {
    l.guard.insert(l.guard.end(), antecedent.front().begin(), antecedent.front().end());
  }
  return consequent;
}

const std::vector<pddl::ObjectId>& Normalizer::objects_of(const std::vector<pddl::TypeId>& types) const {
  const auto [it, inserted] = objects_by_type_.try_emplace(types);
  if (inserted) {
    for (std::size_t o = 0; o < problem_.objects.size(); ++o) {
      if (domain_.has_subtype(problem_.objects[o].types, types)) it->second.emplace_back(o);
    }
  }
  return it->second;
}

std::vector<NormalAction> Normalizer::normalize_action(std::uint32_t schema) const {
  const pddl::Action& action = domain_.actions[schema];
  const Scope scope{action.variables, action.durative};
  Substitution subst(action.variables.size(), kUnbound);
  const Dnf dnf = condition(action.condition, false, TimeSpec::kAtStart, scope, subst);
  std::vector<EffectGroup> groups(1);
  effect(action.effect, TimeSpec::kAtStart, false, 0, scope, subst, groups);

  std::vector<NormalLiteral> mentioned;
  mentions(action.condition, TimeSpec::kAtStart, scope, subst, mentioned);
  std::vector<NormalAction> variants;
  variants.reserve(dnf.size());
  for (std::size_t i = 0; i < dnf.size(); ++i) {
    variants.push_back({schema, static_cast<std::uint32_t>(i), dnf[i], groups, mentioned});
  }
  return variants;
}

std::vector<NormalConjunction> Normalizer::normalize_goal() const {
  const Scope scope{problem_.goal_variables, false};
  Substitution subst(problem_.goal_variables.size(), kUnbound);
  return condition(problem_.goal, false, TimeSpec::kAtStart, scope, subst);
}

Normalizer::Dnf Normalizer::conjoin(const Dnf& a, const Dnf& b, const pddl::SourceLoc& loc) const {
  if (a.size() * b.size() > kMaxDisjuncts) {
    throw pddl::UnsupportedFeature(
        loc, "this condition splits into more than " + std::to_string(kMaxDisjuncts) +
                 " alternatives when its disjunctions and quantifiers are expanded");
  }
  Dnf result;
  result.reserve(a.size() * b.size());
  for (const NormalConjunction& x : a) {
    for (const NormalConjunction& y : b) {
      NormalConjunction& both = result.emplace_back(x);
      both.insert(both.end(), y.begin(), y.end());
    }
  }
  return result;
}

namespace {

void append(std::vector<NormalConjunction>& to, std::vector<NormalConjunction> from, const pddl::SourceLoc& loc) {
  if (to.size() + from.size() > Normalizer::kMaxDisjuncts) {
    throw pddl::UnsupportedFeature(
        loc, "this condition splits into more than " + std::to_string(Normalizer::kMaxDisjuncts) +
                 " alternatives when its disjunctions and quantifiers are expanded");
  }
  for (NormalConjunction& c : from) to.push_back(std::move(c));
}

pddl::Comparison negation(pddl::Comparison c) {
  switch (c) {
    case pddl::Comparison::kLess: return pddl::Comparison::kGreaterEqual;
    case pddl::Comparison::kLessEqual: return pddl::Comparison::kGreater;
    case pddl::Comparison::kGreaterEqual: return pddl::Comparison::kLess;
    case pddl::Comparison::kGreater: return pddl::Comparison::kLessEqual;
    case pddl::Comparison::kEqual: break;
  }
  return c;  // (not (= a b)) is handled by the caller: a < b or a > b
}

}  // namespace

Normalizer::Dnf Normalizer::condition(const Condition& c, bool negated, TimeSpec time, const Scope& scope,
                                      Substitution& subst) const {
  switch (c.kind) {
    case Condition::Kind::kAnd:
    case Condition::Kind::kOr: {
      // A conjunction unless it is an `or`, or a negated `and` (De Morgan).
      const bool conjunctive = (c.kind == Condition::Kind::kAnd) != negated;
      Dnf result = conjunctive ? kTrue : kFalse;
      for (const Condition& child : c.children) {
        Dnf part = condition(child, negated, time, scope, subst);
        if (conjunctive) {
          result = conjoin(result, part, c.loc);
        } else {
          append(result, std::move(part), c.loc);
        }
      }
      return result;
    }
    case Condition::Kind::kNot:
      return condition(c.children.front(), !negated, time, scope, subst);
    case Condition::Kind::kImply: {
      if (!negated) {
        if (std::optional<Dnf> guarded = guarded_implication(c, time, scope, subst)) return std::move(*guarded);
      }
      // a -> b is (or (not a) b); its negation is (and a (not b)).
      Dnf antecedent = condition(c.children[0], !negated, time, scope, subst);
      Dnf consequent = condition(c.children[1], negated, time, scope, subst);
      if (negated) return conjoin(antecedent, consequent, c.loc);
      append(antecedent, std::move(consequent), c.loc);
      return antecedent;
    }
    case Condition::Kind::kExists:
      return quantified(c, negated, negated, time, scope, subst);
    case Condition::Kind::kForall:
      return quantified(c, !negated, negated, time, scope, subst);
    case Condition::Kind::kAtom: {
      NormalLiteral literal;
      literal.kind = NormalLiteral::Kind::kAtom;
      literal.positive = !negated;
      literal.time = time;
      literal.atom = substitute(c.atom, subst);
      literal.loc = c.loc;
      return {{std::move(literal)}};
    }
    case Condition::Kind::kEquals: {
      NormalLiteral literal;
      literal.kind = NormalLiteral::Kind::kEquals;
      literal.positive = !negated;
      literal.time = time;
      literal.lhs = substitute(c.terms[0], subst);
      literal.rhs = substitute(c.terms[1], subst);
      literal.loc = c.loc;
      if (!literal.lhs.is_variable() && !literal.rhs.is_variable()) {
        return (literal.lhs.id == literal.rhs.id) == literal.positive ? kTrue : kFalse;
      }
      return {{std::move(literal)}};
    }
    case Condition::Kind::kCompare: {
      NormalLiteral literal;
      literal.kind = NormalLiteral::Kind::kCompare;
      literal.time = time;
      literal.left = substitute(c.operands[0], subst);
      literal.right = substitute(c.operands[1], subst);
      literal.loc = c.loc;
      if (negated && c.comparison == pddl::Comparison::kEqual) {
        NormalLiteral greater = literal;
        literal.comparison = pddl::Comparison::kLess;
        greater.comparison = pddl::Comparison::kGreater;
        return {{std::move(literal)}, {std::move(greater)}};
      }
      literal.comparison = negated ? negation(c.comparison) : c.comparison;
      return {{std::move(literal)}};
    }
    case Condition::Kind::kTimed:
      return condition(c.children.front(), negated, c.time, scope, subst);
  }
  return kFalse;
}

// forall (conjunctive) or exists over every tuple of objects of the quantified variables.
Normalizer::Dnf Normalizer::quantified(const Condition& c, bool conjunctive, bool negated, TimeSpec time,
                                       const Scope& scope, Substitution& subst) const {
  Dnf result = conjunctive ? kTrue : kFalse;
  for_each_binding(c.variables, scope, subst, [&] {
    Dnf part = condition(c.children.front(), negated, time, scope, subst);
    if (conjunctive) {
      result = conjoin(result, part, c.loc);
    } else {
      append(result, std::move(part), c.loc);
    }
    return !(conjunctive && result.empty());  // already false
  });
  return result;
}

void Normalizer::effect(const Effect& e, TimeSpec time, bool timed, std::size_t group, const Scope& scope,
                        Substitution& subst, std::vector<EffectGroup>& groups) const {
  auto leaf = [&](NormalEffect::Kind kind) {
    NormalEffect out;
    out.kind = kind;
    out.time = time;
    out.loc = e.loc;
    if (kind == NormalEffect::Kind::kNumeric) {
      out.op = e.op;
      out.fluent = substitute(e.fluent, subst);
      out.value = substitute(e.value, subst);
    } else {
      out.atom = substitute(e.atom, subst);
    }
    groups[group].effects.push_back(std::move(out));
  };
  switch (e.kind) {
    case Effect::Kind::kAnd:
      for (const Effect& child : e.children) effect(child, time, timed, group, scope, subst, groups);
      return;
    case Effect::Kind::kAdd: leaf(NormalEffect::Kind::kAdd); return;
    case Effect::Kind::kDelete: leaf(NormalEffect::Kind::kDelete); return;
    case Effect::Kind::kNumeric:
      if (scope.durative && !timed) {
        throw pddl::UnsupportedFeature(e.loc, "continuous effects (using #t) are not supported by the grounder");
      }
      leaf(NormalEffect::Kind::kNumeric);
      return;
    case Effect::Kind::kTimed:
      for (const Effect& child : e.children) effect(child, e.time, true, group, scope, subst, groups);
      return;
    case Effect::Kind::kForall:
      for_each_binding(e.variables, scope, subst, [&] {
        effect(e.children.front(), time, timed, group, scope, subst, groups);
        return true;
      });
      return;
    case Effect::Kind::kWhen: {
      const Dnf guard = condition(e.condition, false, time, scope, subst);
      for (const NormalConjunction& disjunct : guard) {
        NormalConjunction combined = groups[group].condition;
        combined.insert(combined.end(), disjunct.begin(), disjunct.end());
        groups.push_back({std::move(combined), {}});
        const std::size_t inner = groups.size() - 1;
        effect(e.children.front(), time, timed, inner, scope, subst, groups);
        if (guard.size() > 1) {
          for (const NormalEffect& made : groups[inner].effects) {
            if (made.kind == NormalEffect::Kind::kNumeric) {
              // Two disjuncts holding at once would apply the update twice.
              throw pddl::UnsupportedFeature(
                  e.loc, "a numeric effect under a disjunctive 'when' condition is not supported");
            }
          }
        }
      }
      return;
    }
  }
}

pddl::Term Normalizer::substitute(const pddl::Term& t, const Substitution& subst) const {
  if (t.is_variable() && subst[t.id] != kUnbound) return pddl::Term::object(pddl::ObjectId{subst[t.id]});
  return t;
}

pddl::Atom Normalizer::substitute(const pddl::Atom& a, const Substitution& subst) const {
  pddl::Atom out = a;
  for (pddl::Term& t : out.args) t = substitute(t, subst);
  return out;
}

pddl::FunctionTerm Normalizer::substitute(const pddl::FunctionTerm& f, const Substitution& subst) const {
  pddl::FunctionTerm out = f;
  for (pddl::Term& t : out.args) t = substitute(t, subst);
  return out;
}

pddl::NumericExpr Normalizer::substitute(const pddl::NumericExpr& e, const Substitution& subst) const {
  if (e.kind == pddl::NumericExpr::Kind::kContinuousTime) {
    throw pddl::UnsupportedFeature(e.loc, "continuous effects (using #t) are not supported by the grounder");
  }
  pddl::NumericExpr out;
  out.kind = e.kind;
  out.number = e.number;
  out.loc = e.loc;
  if (e.kind == pddl::NumericExpr::Kind::kFluent) out.fluent = substitute(e.fluent, subst);
  out.args.reserve(e.args.size());
  for (const pddl::NumericExpr& arg : e.args) out.args.push_back(substitute(arg, subst));
  return out;
}

}  // namespace dartplan::ground
