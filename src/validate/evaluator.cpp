#include "evaluator.hpp"

#include <algorithm>

namespace dartplan::validate {

using pddl::Condition;
using pddl::Effect;
using pddl::NumericExpr;
using pddl::TimeSpec;

namespace {

std::vector<std::uint32_t> binding_ids(const Binding& binding) {
  std::vector<std::uint32_t> ids;
  ids.reserve(binding.values.size());
  for (const pddl::ObjectId o : binding.values) ids.push_back(packed(o));
  return ids;
}

bool compare_values(pddl::Comparison comparison, const Rational& a, const Rational& b) {
  switch (comparison) {
    case pddl::Comparison::kLess: return a < b;
    case pddl::Comparison::kLessEqual: return a <= b;
    case pddl::Comparison::kEqual: return a == b;
    case pddl::Comparison::kGreaterEqual: return a >= b;
    case pddl::Comparison::kGreater: return a > b;
  }
  return false;
}

}  // namespace

Evaluator::Evaluator(const pddl::Domain& domain, const pddl::Problem& problem)
    : domain_(domain), problem_(problem) {}

const std::vector<pddl::ObjectId>& Evaluator::objects_of(const std::vector<pddl::TypeId>& types) const {
  for (const auto& [key, objects] : objects_by_type_) {
    if (key == types) return objects;
  }
  std::vector<pddl::ObjectId> objects;
  for (std::size_t i = 0; i < problem_.objects.size(); ++i) {
    if (domain_.has_subtype(problem_.objects[i].types, types)) objects.emplace_back(i);
  }
  objects_by_type_.emplace_back(types, std::move(objects));
  return objects_by_type_.back().second;
}

template <class Visit>
bool Evaluator::for_each_binding(const std::vector<pddl::VariableId>& variables, std::size_t i,
                                 Binding& binding, Visit visit) const {
  if (i == variables.size()) return visit();
  const pddl::VariableId v = variables[i];
  if (binding.values.size() <= v.index()) binding.values.resize(v.index() + 1);
  for (const pddl::ObjectId object : objects_of((*binding.variables)[v.index()].types)) {
    binding.values[v.index()] = object;
    if (!visit()) return false;
  }
  return true;
}

GroundKey Evaluator::ground(std::uint32_t head, const std::vector<pddl::Term>& args, const Binding& binding) {
  GroundKey key;
  key.ids.reserve(args.size() + 1);
  key.ids.push_back(head);
  for (const pddl::Term& t : args) key.ids.push_back(t.is_variable() ? binding[t.id] : t.id);
  return key;
}

GroundKey Evaluator::ground(const pddl::Atom& atom, const Binding& binding) const {
  return ground(packed(atom.predicate), atom.args, binding);
}

GroundKey Evaluator::ground(const pddl::FunctionTerm& fluent, const Binding& binding) const {
  return ground(packed(fluent.function), fluent.args, binding);
}

namespace {

Rational literal(const pddl::Number& number, const Rational*) { return number.exact(); }
double literal(const pddl::Number& number, const double*) { return number.value; }
Rational from_state(const Rational& value, const Rational*) { return value; }
double from_state(const Rational& value, const double*) { return value.to_double(); }
bool is_zero(const Rational& value) { return value.is_zero(); }
bool is_zero(double value) { return value == 0.0; }

}  // namespace

// One evaluation for both exact and IEEE double arithmetic; `Num` is Rational or double.
template <class Num>
Num Evaluator::evaluate(const NumericExpr& expr, const Binding& binding, const WorldState& state,
                        const Num* duration, const Num* total_time) const {
  switch (expr.kind) {
    case NumericExpr::Kind::kNumber: return literal(expr.number, duration);
    case NumericExpr::Kind::kFluent: {
      const GroundKey key = ground(expr.fluent, binding);
      const auto it = state.values.find(key);
      if (it == state.values.end()) throw EvaluationError(fluent_text(key) + " has no value");
      return from_state(it->second, duration);
    }
    case NumericExpr::Kind::kDuration:
      if (duration == nullptr) throw EvaluationError("?duration outside a durative action");
      return *duration;
    case NumericExpr::Kind::kTotalTime:
      if (total_time != nullptr) return *total_time;
      [[fallthrough]];
    case NumericExpr::Kind::kContinuousTime:
      throw EvaluationError(std::string(pddl::to_string(expr.kind)) + " cannot be evaluated here");
    case NumericExpr::Kind::kNegate: return -evaluate(expr.args[0], binding, state, duration, total_time);
    case NumericExpr::Kind::kSubtract:
      return evaluate(expr.args[0], binding, state, duration, total_time) -
             evaluate(expr.args[1], binding, state, duration, total_time);
    case NumericExpr::Kind::kDivide: {
      const Num divisor = evaluate(expr.args[1], binding, state, duration, total_time);
      if (is_zero(divisor)) throw EvaluationError("division by zero");
      return evaluate(expr.args[0], binding, state, duration, total_time) / divisor;
    }
    case NumericExpr::Kind::kAdd:
    case NumericExpr::Kind::kMultiply: {
      const bool add = expr.kind == NumericExpr::Kind::kAdd;
      Num result = evaluate(expr.args[0], binding, state, duration, total_time);
      for (std::size_t i = 1; i < expr.args.size(); ++i) {
        const Num next = evaluate(expr.args[i], binding, state, duration, total_time);
        result = add ? result + next : result * next;
      }
      return result;
    }
  }
  return {};
}

Rational Evaluator::value(const NumericExpr& expr, const Binding& binding, const WorldState& state,
                          const Rational* duration, const Rational* total_time) const {
  return evaluate(expr, binding, state, duration, total_time);
}

double Evaluator::value_double(const NumericExpr& expr, const Binding& binding, const WorldState& state,
                               const double* duration) const {
  return evaluate<double>(expr, binding, state, duration, nullptr);
}

bool Evaluator::compare(const Condition& c, const Binding& binding, const WorldState& state,
                        const Rational* duration) const {
  return compare_values(c.comparison, value(c.operands[0], binding, state, duration),
                        value(c.operands[1], binding, state, duration));
}

bool Evaluator::holds(const Condition& c, Binding& binding, const WorldState& state,
                      std::optional<TimeSpec> phase, const Rational* duration) const {
  switch (c.kind) {
    case Condition::Kind::kAnd:
      return std::all_of(c.children.begin(), c.children.end(),
                         [&](const Condition& x) { return holds(x, binding, state, phase, duration); });
    case Condition::Kind::kOr:
      return std::any_of(c.children.begin(), c.children.end(),
                         [&](const Condition& x) { return holds(x, binding, state, phase, duration); });
    case Condition::Kind::kNot: return !holds(c.children[0], binding, state, phase, duration);
    case Condition::Kind::kImply:
      return !holds(c.children[0], binding, state, phase, duration) ||
             holds(c.children[1], binding, state, phase, duration);
    case Condition::Kind::kExists: {
      bool found = false;
      for_each_binding(c.variables, 0, binding, [&] {
        found = holds(c.children[0], binding, state, phase, duration);
        return !found;
      });
      return found;
    }
    case Condition::Kind::kForall:
      return for_each_binding(c.variables, 0, binding,
                              [&] { return holds(c.children[0], binding, state, phase, duration); });
    case Condition::Kind::kAtom: return state.atoms.count(ground(c.atom, binding)) != 0;
    case Condition::Kind::kEquals: {
      auto object = [&](const pddl::Term& t) { return t.is_variable() ? binding[t.id] : t.id; };
      return object(c.terms[0]) == object(c.terms[1]);
    }
    case Condition::Kind::kCompare: return compare(c, binding, state, duration);
    case Condition::Kind::kTimed:
      return !phase || c.time != *phase || holds(c.children[0], binding, state, std::nullopt, duration);
  }
  return false;
}

void Evaluator::reads(const NumericExpr& expr, const Binding& binding, Footprint& out) const {
  if (expr.kind == NumericExpr::Kind::kFluent) out.fluent_reads.push_back(ground(expr.fluent, binding));
  for (const NumericExpr& arg : expr.args) reads(arg, binding, out);
}

void Evaluator::reads(const Condition& c, Binding& binding, std::optional<TimeSpec> phase,
                      Footprint& out) const {
  switch (c.kind) {
    case Condition::Kind::kAtom: out.reads.push_back(ground(c.atom, binding)); return;
    case Condition::Kind::kCompare:
      reads(c.operands[0], binding, out);
      reads(c.operands[1], binding, out);
      return;
    case Condition::Kind::kEquals: return;
    case Condition::Kind::kTimed:
      if (!phase || c.time == *phase) reads(c.children[0], binding, std::nullopt, out);
      return;
    case Condition::Kind::kExists:
    case Condition::Kind::kForall:
      for_each_binding(c.variables, 0, binding, [&] {
        reads(c.children[0], binding, phase, out);
        return true;
      });
      return;
    default:
      for (const Condition& child : c.children) reads(child, binding, phase, out);
  }
}

void Evaluator::effects(const Effect& effect, Binding& binding, const WorldState& state,
                        std::optional<TimeSpec> phase, const Rational* duration, WhenMemo& memo,
                        Changes& changes, Footprint& footprint) const {
  effects_inside(effect, binding, state, phase, !phase.has_value(), duration, memo, changes, footprint);
}

void Evaluator::effects_inside(const Effect& e, Binding& binding, const WorldState& state,
                               std::optional<TimeSpec> phase, bool in_phase, const Rational* duration,
                               WhenMemo& memo, Changes& changes, Footprint& footprint) const {
  switch (e.kind) {
    case Effect::Kind::kAnd:
      for (const Effect& child : e.children) {
        effects_inside(child, binding, state, phase, in_phase, duration, memo, changes, footprint);
      }
      return;
    case Effect::Kind::kTimed:
      if (phase && e.time == *phase) {
        effects_inside(e.children[0], binding, state, phase, true, duration, memo, changes, footprint);
      }
      return;
    case Effect::Kind::kForall:
      for_each_binding(e.variables, 0, binding, [&] {
        effects_inside(e.children[0], binding, state, phase, in_phase, duration, memo, changes, footprint);
        return true;
      });
      return;
    case Effect::Kind::kWhen: {
      // The condition's at-start part is read at the start, its at-end part at the end; the
      // effect happens only if every part held when it was read.
      bool fires = true;
      if (phase) {
        const auto key = std::make_pair(&e, binding_ids(binding));
        if (*phase == TimeSpec::kAtStart) {
          fires = holds(e.condition, binding, state, TimeSpec::kAtStart, duration);
          memo[key] = fires;
          reads(e.condition, binding, TimeSpec::kAtStart, footprint);
        } else {
          const auto it = memo.find(key);
          fires = (it == memo.end() || it->second) && holds(e.condition, binding, state, TimeSpec::kAtEnd, duration);
          reads(e.condition, binding, TimeSpec::kAtEnd, footprint);
        }
      } else {
        fires = holds(e.condition, binding, state, std::nullopt, duration);
        reads(e.condition, binding, std::nullopt, footprint);
      }
      if (fires) effects_inside(e.children[0], binding, state, phase, in_phase, duration, memo, changes, footprint);
      return;
    }
    case Effect::Kind::kAdd:
      if (in_phase) {
        changes.adds.push_back(ground(e.atom, binding));
        footprint.adds.push_back(changes.adds.back());
      }
      return;
    case Effect::Kind::kDelete:
      if (in_phase) {
        changes.deletes.push_back(ground(e.atom, binding));
        footprint.deletes.push_back(changes.deletes.back());
      }
      return;
    case Effect::Kind::kNumeric:
      if (in_phase) {
        const GroundKey fluent = ground(e.fluent, binding);
        // Only an assignment gives a fluent without a value one; increasing it is undefined.
        if (e.op != pddl::AssignOp::kAssign && state.values.count(fluent) == 0) {
          throw EvaluationError(fluent_text(fluent) + " has no value to " + pddl::to_string(e.op));
        }
        changes.assignments.push_back({fluent, e.op, value(e.value, binding, state, duration)});
        reads(e.value, binding, footprint);
        const bool additive = e.op == pddl::AssignOp::kIncrease || e.op == pddl::AssignOp::kDecrease;
        footprint.fluent_writes.push_back({fluent, additive});
      }
      return;
  }
}

Evaluator::Explanation Evaluator::explain(const Condition& c, Binding& binding, const WorldState& state,
                                          std::optional<TimeSpec> phase, const Rational* duration) const {
  switch (c.kind) {
    case Condition::Kind::kAnd:
      for (const Condition& child : c.children) {
        if (!holds(child, binding, state, phase, duration)) return explain(child, binding, state, phase, duration);
      }
      break;
    case Condition::Kind::kTimed:
      if (!phase || c.time == *phase) return explain(c.children[0], binding, state, std::nullopt, duration);
      break;
    case Condition::Kind::kForall: {
      std::optional<Explanation> reason;
      for_each_binding(c.variables, 0, binding, [&] {
        if (holds(c.children[0], binding, state, phase, duration)) return true;
        reason = explain(c.children[0], binding, state, phase, duration);
        return false;
      });
      if (reason) return *reason;
      break;
    }
    case Condition::Kind::kAtom: {
      GroundKey key = ground(c.atom, binding);
      return {atom_text(key) + " is false", std::move(key)};
    }
    case Condition::Kind::kNot:
      if (c.children[0].kind == Condition::Kind::kAtom) {
        GroundKey key = ground(c.children[0].atom, binding);
        return {atom_text(key) + " is true, but must be false", std::move(key)};
      }
      break;
    case Condition::Kind::kCompare: {
      const Rational a = value(c.operands[0], binding, state, duration);
      const Rational b = value(c.operands[1], binding, state, duration);
      return {std::string("the comparison (") + pddl::to_string(c.comparison) + " " + a.to_decimal(3) + " " +
                  b.to_decimal(3) + ") is false",
              std::nullopt};
    }
    default: break;
  }
  return {std::string(c.kind == Condition::Kind::kOr ? "a disjunction" : "a condition") + " is false", std::nullopt};
}

std::string Evaluator::key_text(const std::string& head, const GroundKey& key) const {
  std::string text = "(" + head;
  for (std::size_t i = 1; i < key.ids.size(); ++i) text += " " + problem_.objects[key.ids[i]].name;
  return text + ")";
}

std::string Evaluator::atom_text(const GroundKey& key) const { return key_text(domain_.predicates[key.ids[0]].name, key); }

std::string Evaluator::fluent_text(const GroundKey& key) const { return key_text(domain_.functions[key.ids[0]].name, key); }

}  // namespace dartplan::validate
