#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dartplan/pddl/ids.hpp"
#include "dartplan/pddl/source.hpp"

namespace dartplan::pddl {

// An argument of an atom or function term: a variable of the enclosing action (or quantifier),
// or an object (a domain constant or a problem object). No position of its own: the parser
// checks terms where it reads them, and a problem's million initial facts hold millions.
struct Term {
  enum class Kind : std::uint8_t { kVariable, kObject };
  Kind kind = Kind::kObject;
  std::uint32_t id = 0;  // VariableId or ObjectId value, by kind

  static Term variable(VariableId v) { return {Kind::kVariable, packed(v)}; }
  static Term object(ObjectId o) { return {Kind::kObject, packed(o)}; }
  bool is_variable() const { return kind == Kind::kVariable; }
  VariableId variable_id() const { return VariableId{id}; }
  ObjectId object_id() const { return ObjectId{id}; }
};

// A predicate applied to terms, e.g. (train-at ?tr ?from).
struct Atom {
  PredicateId predicate;
  std::vector<Term> args;
  SourceLoc loc;
};

// A function applied to terms, e.g. (distance ?from ?to).
struct FunctionTerm {
  FunctionId function;
  std::vector<Term> args;
  SourceLoc loc;
};

// A declared name with its type: a parameter, a quantified variable, a constant or an object.
// For a variable, more than one type means `(either t1 t2 ...)`: its value has one of them. An
// object declared more than once with different types has all of them.
struct TypedName {
  std::string name;
  std::vector<TypeId> types;
  SourceLoc loc;
};

}  // namespace dartplan::pddl
