#pragma once

// Evaluates lifted conditions and expressions of a domain under a binding of their variables,
// in a WorldState. Durative conditions are read one time point at a time (`phase`): timed
// parts for other time points count as true.

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "dartplan/pddl/domain.hpp"
#include "dartplan/pddl/problem.hpp"
#include "world_state.hpp"

namespace dartplan::validate {

// A numeric expression without a value: an unset fluent, a division by zero.
class EvaluationError : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Values for the variables of one action (or of the goal), indexed by VariableId; the table
// gives the types quantifiers range over.
struct Binding {
  const std::vector<pddl::TypedName>* variables = nullptr;
  std::vector<pddl::ObjectId> values;

  std::uint32_t operator[](std::size_t variable) const { return packed(values[variable]); }
};

// What a happening touches, for interference checks.
struct Footprint {
  std::vector<GroundKey> reads;
  std::vector<GroundKey> adds;
  std::vector<GroundKey> deletes;
  std::vector<GroundKey> fluent_reads;
  struct Write {
    GroundKey fluent;
    bool additive;  // increase or decrease: commutes with other additive writes
  };
  std::vector<Write> fluent_writes;
};

// The changes a happening makes, evaluated in the state before it.
struct Changes {
  std::vector<GroundKey> adds;
  std::vector<GroundKey> deletes;
  struct Assignment {
    GroundKey fluent;
    pddl::AssignOp op;
    Rational value;
  };
  std::vector<Assignment> assignments;
};

// For a durative conditional effect whose condition is read at start and whose effect comes
// at the end: whether the start part held, per `when` node and binding.
using WhenMemo = std::map<std::pair<const pddl::Effect*, std::vector<std::uint32_t>>, bool>;

class Evaluator {
 public:
  Evaluator(const pddl::Domain& domain, const pddl::Problem& problem);

  GroundKey ground(const pddl::Atom& atom, const Binding& binding) const;
  GroundKey ground(const pddl::FunctionTerm& fluent, const Binding& binding) const;

  bool holds(const pddl::Condition& condition, Binding& binding, const WorldState& state,
             std::optional<pddl::TimeSpec> phase, const Rational* duration) const;
  // `total_time`, if given, is the value of total-time (in a metric).
  Rational value(const pddl::NumericExpr& expr, const Binding& binding, const WorldState& state,
                 const Rational* duration, const Rational* total_time = nullptr) const;

  // The same in IEEE double arithmetic, as VAL computes (ValidatorOptions::float_durations).
  double value_double(const pddl::NumericExpr& expr, const Binding& binding, const WorldState& state,
                      const double* duration) const;

  // The atoms and fluents a condition or expression mentions (in `phase`), into `out`.
  void reads(const pddl::Condition& condition, Binding& binding, std::optional<pddl::TimeSpec> phase,
             Footprint& out) const;
  void reads(const pddl::NumericExpr& expr, const Binding& binding, Footprint& out) const;

  // The changes `effect` makes at `phase` (nullopt for an instantaneous action), evaluated in
  // `state`, and what they touch. Conditions of `when` effects are read too.
  void effects(const pddl::Effect& effect, Binding& binding, const WorldState& state,
               std::optional<pddl::TimeSpec> phase, const Rational* duration, WhenMemo& memo,
               Changes& changes, Footprint& footprint) const;

  // Why `condition` is false: the first false part, as "(free p6) is false", and that atom.
  struct Explanation {
    std::string text;
    std::optional<GroundKey> atom;
  };
  Explanation explain(const pddl::Condition& condition, Binding& binding, const WorldState& state,
                      std::optional<pddl::TimeSpec> phase, const Rational* duration) const;

  // The objects of one of `types` (an `either` list).
  const std::vector<pddl::ObjectId>& objects_of(const std::vector<pddl::TypeId>& types) const;

  std::string atom_text(const GroundKey& key) const;
  std::string fluent_text(const GroundKey& key) const;

 private:
  static GroundKey ground(std::uint32_t head, const std::vector<pddl::Term>& args, const Binding& binding);
  std::string key_text(const std::string& head, const GroundKey& key) const;
  template <class Num>
  Num evaluate(const pddl::NumericExpr& expr, const Binding& binding, const WorldState& state,
               const Num* duration, const Num* total_time) const;
  template <class Visit>
  bool for_each_binding(const std::vector<pddl::VariableId>& variables, std::size_t i, Binding& binding,
                        Visit visit) const;
  void effects_inside(const pddl::Effect& effect, Binding& binding, const WorldState& state,
                      std::optional<pddl::TimeSpec> phase, bool in_phase, const Rational* duration,
                      WhenMemo& memo, Changes& changes, Footprint& footprint) const;
  bool compare(const pddl::Condition& condition, const Binding& binding, const WorldState& state,
               const Rational* duration) const;

  const pddl::Domain& domain_;
  const pddl::Problem& problem_;
  mutable std::vector<std::pair<std::vector<pddl::TypeId>, std::vector<pddl::ObjectId>>> objects_by_type_;
};

}  // namespace dartplan::validate
