#pragma once

#include <map>
#include <optional>
#include <span>
#include <vector>

#include "dartplan/ground/normal_action.hpp"
#include "dartplan/pddl/domain.hpp"
#include "dartplan/pddl/problem.hpp"
#include "dartplan/core/rational.hpp"
#include "relation_index.hpp"
#include "tuple_table.hpp"

namespace dartplan::ground {

// What never changes: predicates no effect or timed literal touches, functions no numeric
// effect updates, and their initial facts and values. Grounding folds these into the actions.
class StaticInfo {
 public:
  StaticInfo(const pddl::Domain& domain, const pddl::Problem& problem, const std::vector<NormalAction>& actions);

  bool is_static(pddl::PredicateId p) const { return static_predicate_[p.index()]; }
  bool is_static(pddl::FunctionId f) const { return static_function_[f.index()]; }

  // The static facts (true initially, hence always), as tuples (predicate, args...).
  const TupleTable& facts() const { return facts_; }
  const RelationIndex& fact_index() const { return fact_index_; }
  bool holds(pddl::PredicateId p, std::span<const std::uint32_t> args) const {
    return facts_.find(packed(p), args).has_value();
  }
  // The initial value of a function term, static or not; nullopt if :init gives none.
  std::optional<Rational> initial_value(pddl::FunctionId f, std::span<const std::uint32_t> args) const;

  // False if no effect or timed literal can ever add or delete this ground atom (of a changing
  // predicate): it keeps its initial truth value, and grounding folds it like a static fact.
  bool may_change(pddl::PredicateId p, std::span<const std::uint32_t> args) const;
  // False if no instance of `pattern` (its variables typed by `variables`) can ever change.
  bool may_change(const pddl::Atom& pattern, const std::vector<pddl::TypedName>& variables) const;

  std::size_t num_static_predicates() const;
  std::size_t num_static_functions() const;

 private:
  // An atom some effect or timed literal changes, with each argument an object or the objects
  // a variable ranges over.
  struct ChangedPattern {
    struct Arg {
      std::uint32_t object;                 // kAnyOf if a variable
      std::uint32_t variable;               // its VariableId, for a variable
      const std::vector<bool>* objects;     // by ObjectId, for a variable
    };
    std::vector<Arg> args;
  };
  static constexpr std::uint32_t kAnyOf = UINT32_MAX;
  const std::vector<bool>& objects_of(const std::vector<pddl::TypeId>& types);
  std::vector<bool> objects_of_types(const std::vector<pddl::TypeId>& types) const;

  const pddl::Domain& domain_;
  const pddl::Problem& problem_;
  std::vector<std::vector<ChangedPattern>> changed_;  // by predicate
  std::map<std::vector<pddl::TypeId>, std::vector<bool>> objects_by_type_;
  std::vector<bool> static_predicate_;
  std::vector<bool> static_function_;
  TupleTable facts_;
  RelationIndex fact_index_{facts_};
  TupleTable value_keys_;
  std::vector<Rational> values_;
};

}  // namespace dartplan::ground
