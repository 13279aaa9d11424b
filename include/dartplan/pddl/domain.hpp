#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "dartplan/pddl/condition.hpp"
#include "dartplan/pddl/effect.hpp"
#include "dartplan/pddl/expression.hpp"
#include "dartplan/pddl/ids.hpp"
#include "dartplan/pddl/requirements.hpp"
#include "dartplan/pddl/source.hpp"
#include "dartplan/pddl/term.hpp"

namespace dartplan::pddl {

struct TypeDecl {
  std::string name;
  std::vector<TypeId> parents;  // empty only for `object`
  SourceLoc loc;
};

struct PredicateDecl {
  std::string name;
  std::vector<TypedName> params;
  SourceLoc loc;
};

struct FunctionDecl {
  std::string name;
  std::vector<TypedName> params;
  SourceLoc loc;
};

// A constraint on ?duration: `(= ?duration e)`, `(<= ?duration e)`, `(>= ?duration e)`,
// optionally `(at end (...))` (evaluated in the state at the end).
struct DurationConstraint {
  Comparison comparison = Comparison::kEqual;
  NumericExpr value;
  TimeSpec time = TimeSpec::kAtStart;
  SourceLoc loc;
};

// An instantaneous `:action` or a `:durative-action`. Its variable table holds the parameters
// first, then every variable a quantifier inside it introduces.
struct Action {
  std::string name;
  bool durative = false;
  std::vector<TypedName> variables;
  std::size_t num_parameters = 0;
  std::vector<DurationConstraint> duration;  // durative only
  Condition condition;                      // :precondition or :condition
  Effect effect;
  SourceLoc loc;
};

// `(:derived (p ?x - t) condition)`.
struct DerivedPredicate {
  PredicateId predicate;
  std::vector<TypedName> variables;  // the head's parameters first, then quantified ones
  std::size_t num_parameters = 0;
  Condition condition;
  SourceLoc loc;
};

// Name lookup for one declaration table.
template <class Id>
class NameIndex {
 public:
  std::optional<Id> find(const std::string& name) const {
    const auto it = ids_.find(name);
    if (it == ids_.end()) return std::nullopt;
    return it->second;
  }
  // False if the name is taken already.
  bool insert(const std::string& name, Id id) { return ids_.emplace(name, id).second; }

 private:
  std::unordered_map<std::string, Id> ids_;
};

struct Domain {
  std::shared_ptr<const SourceFile> source;
  std::string name;
  SourceLoc name_loc;
  Requirements requirements;
  std::vector<TypeDecl> types;        // types[0] is `object`
  std::vector<TypedName> constants;   // ObjectId 0..constants.size()-1
  std::vector<PredicateDecl> predicates;
  std::vector<FunctionDecl> functions;
  std::vector<Action> actions;
  std::vector<DerivedPredicate> derived;

  NameIndex<TypeId> type_index;
  NameIndex<ObjectId> constant_index;
  NameIndex<PredicateId> predicate_index;
  NameIndex<FunctionId> function_index;

  // True if `sub` is `super` or descends from it.
  bool is_subtype(TypeId sub, TypeId super) const;
  // True if one of the types in `some` is a subtype of one in `super`.
  bool has_subtype(const std::vector<TypeId>& some, const std::vector<TypeId>& super) const;
  // True if some object could be of one of `a` and of one of `b` (one is a subtype of the other).
  bool types_overlap(const std::vector<TypeId>& a, const std::vector<TypeId>& b) const;
  // "truck" or "(either truck plane)".
  std::string type_name(const std::vector<TypeId>& types) const;
};

}  // namespace dartplan::pddl
