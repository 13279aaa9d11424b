#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <vector>

#include "dartplan/ground/normal_action.hpp"
#include "dartplan/pddl/domain.hpp"
#include "dartplan/pddl/problem.hpp"

namespace dartplan::ground {

// Rewrites the conditions and effects of a domain, for one problem's objects, into the normal
// form of normal_action.hpp. Rejects what the grounder does not support (derived predicates,
// continuous effects, a disjunction too large to split) with pddl::UnsupportedFeature naming the
// construct and its position.
class Normalizer {
 public:
  // A condition may split into at most this many variants.
  static constexpr std::size_t kMaxDisjuncts = 256;

  Normalizer(const pddl::Domain& domain, const pddl::Problem& problem);

  // The variants of action schema `schema`; none if its condition can never hold.
  std::vector<NormalAction> normalize_action(std::uint32_t schema) const;
  // The goal as a disjunction of conjunctions.
  std::vector<NormalConjunction> normalize_goal() const;

  // The objects that have one of `types` (an `either` list), in ObjectId order.
  const std::vector<pddl::ObjectId>& objects_of(const std::vector<pddl::TypeId>& types) const;

 private:
  // Values of quantified variables, by VariableId; kUnbound for parameters.
  using Substitution = std::vector<std::uint32_t>;
  static constexpr std::uint32_t kUnbound = UINT32_MAX;
  using Dnf = std::vector<NormalConjunction>;
  struct Scope;

  Dnf condition(const pddl::Condition& c, bool negated, pddl::TimeSpec time, const Scope& scope,
                Substitution& subst) const;
  Dnf quantified(const pddl::Condition& c, bool conjunctive, bool negated, pddl::TimeSpec time,
                 const Scope& scope, Substitution& subst) const;
  void effect(const pddl::Effect& e, pddl::TimeSpec time, bool timed, std::size_t group,
              const Scope& scope, Substitution& subst, std::vector<EffectGroup>& groups) const;
  Dnf conjoin(const Dnf& a, const Dnf& b, const pddl::SourceLoc& loc) const;
  std::optional<Dnf> guarded_implication(const pddl::Condition& c, pddl::TimeSpec time, const Scope& scope,
                                         Substitution& subst) const;
  bool is_static(const NormalLiteral& literal) const;
  bool for_each_binding(const std::vector<pddl::VariableId>& variables, const Scope& scope, Substitution& subst,
                        const std::function<bool()>& visit) const;
  void mentions(const pddl::Condition& c, pddl::TimeSpec time, const Scope& scope, Substitution& subst,
                std::vector<NormalLiteral>& out) const;

  pddl::Term substitute(const pddl::Term& t, const Substitution& subst) const;
  pddl::Atom substitute(const pddl::Atom& a, const Substitution& subst) const;
  pddl::FunctionTerm substitute(const pddl::FunctionTerm& f, const Substitution& subst) const;
  pddl::NumericExpr substitute(const pddl::NumericExpr& e, const Substitution& subst) const;

  const pddl::Domain& domain_;
  const pddl::Problem& problem_;
  mutable std::map<std::vector<pddl::TypeId>, std::vector<pddl::ObjectId>> objects_by_type_;
  std::vector<bool> changed_predicates_;  // by PredicateId: some effect or timed literal writes it
};

}  // namespace dartplan::ground
