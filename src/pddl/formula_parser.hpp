#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dartplan/pddl/condition.hpp"
#include "dartplan/pddl/domain.hpp"
#include "dartplan/pddl/effect.hpp"
#include "dartplan/pddl/expression.hpp"
#include "dartplan/pddl/sexpr.hpp"
#include "dartplan/pddl/term.hpp"
#include "forms.hpp"

namespace dartplan::pddl {

// The types a type form names: `t` or `(either t u)`; nullptr means `object`.
// Throws UndefinedType for an undeclared name.
std::vector<TypeId> resolve_type(const Domain& domain, const SExpr* type_form);

// Declares typed names (constants or objects) into a table; throws DuplicateDeclaration.
void declare_objects(const Domain& domain, const std::vector<forms::TypedItem>& items,
                     std::vector<TypedName>& objects, NameIndex<ObjectId>& index,
                     const char* what);

// The same in two steps, for a typed list read as it comes, whose names come before their type:
// each name is declared (or found again) at once, and typed when its type arrives.
class ObjectDeclarations {
 public:
  ObjectDeclarations(const Domain& domain, std::vector<TypedName>& objects, NameIndex<ObjectId>& index, const char* what)
      : domain_(domain), objects_(objects), index_(index), what_(what) {}

  void name(const SExpr& item);
  // Types the names since the last call (nullptr: `object`).
  void type(const SExpr* type_form);
  bool untyped() const { return !pending_.empty(); }

 private:
  struct Pending {
    ObjectId id;
    bool again;  // declared before: the types are added, or it is a duplicate
    SourceLoc loc;
  };
  const Domain& domain_;
  std::vector<TypedName>& objects_;
  NameIndex<ObjectId>& index_;
  const char* what_;
  std::vector<Pending> pending_;
};

// Where a formula stands decides what it may contain.
enum class FormulaSite {
  kAction,          // :precondition and :effect of an :action
  kDurativeAction,  // :duration, :condition and :effect of a :durative-action
  kDerived,         // the body of a :derived predicate
  kGoal,            // :goal of a problem
  kInit,            // facts and values of :init (ground)
  kMetric,          // :metric of a problem (ground, total-time allowed)
};

// Parses and checks conditions, effects and numeric expressions against a domain, with names
// of objects resolved in `objects` and variables declared into `variables`.
class FormulaParser {
 public:
  FormulaParser(const Domain& domain, const NameIndex<ObjectId>& object_index,
                const std::vector<TypedName>& objects, std::vector<TypedName>& variables,
                FormulaSite site);

  // Declares the typed variables list.items[first..] in the innermost scope.
  std::vector<VariableId> declare_variables(const SExpr& list, std::size_t first);

  Condition condition(const SExpr& form);
  Effect effect(const SExpr& form);
  NumericExpr numeric(const SExpr& form);
  std::vector<DurationConstraint> duration(const SExpr& form);
  Atom atom(const SExpr& form);
  FunctionTerm function_term(const SExpr& form);

 private:
  // Checks that a time specifier may stand here and enters it.
  void enter_timed(const SExpr& form, TimeSpec time);
  Condition timed_condition(const SExpr& form, TimeSpec time);
  Condition quantified_condition(const SExpr& form, Condition::Kind kind);
  Condition comparison(const SExpr& form, Comparison comparison);
  Condition leaf_condition(Condition condition);
  Effect timed_effect(const SExpr& form, TimeSpec time);
  Effect numeric_effect(const SExpr& form, AssignOp op);
  Effect leaf_effect(Effect effect);
  void duration_constraints(const SExpr& form, TimeSpec time, std::vector<DurationConstraint>& out);
  NumericExpr arithmetic(const SExpr& form, NumericExpr::Kind kind);
  Term term(const SExpr& form);
  void check_arguments(const std::vector<TypedName>& params, const std::vector<Term>& args,
                       const SExpr& form, const std::string& what);
  const std::vector<TypeId>& types_of(const Term& term) const;
  bool is_term_form(const SExpr& form) const;

  // A timed form: `(at start x)`, `(at end x)`, `(over all x)`; else nullopt.
  static std::optional<TimeSpec> time_of(const SExpr& form);

  const Domain& domain_;
  const NameIndex<ObjectId>& object_index_;
  const std::vector<TypedName>& objects_;
  std::vector<TypedName>& variables_;
  FormulaSite site_;
  std::vector<std::pair<std::string, VariableId>> scope_;  // innermost last
  bool in_timed_ = false;  // inside at start / over all / at end
  TimeSpec current_time_ = TimeSpec::kAtStart;  // which one, while in_timed_
  bool continuous_allowed_ = false;  // inside the value of an untimed numeric effect
};

}  // namespace dartplan::pddl
