#include "dartplan/io/pddl_printer.hpp"

#include <string>

namespace dartplan::io {

using pddl::Condition;
using pddl::Effect;
using pddl::NumericExpr;

namespace {

template <class Item, class Print>
std::string joined(const std::vector<Item>& items, Print print) {
  std::string text;
  for (const Item& item : items) text += " " + print(item);
  return text;
}

}  // namespace

std::string PddlPrinter::term(const pddl::Term& term) const {
  if (!term.is_variable()) return objects_[term.id].name;
  return variables_ != nullptr ? (*variables_)[term.id].name : "?" + std::to_string(term.id);
}

std::string PddlPrinter::atom(const pddl::Atom& atom) const {
  return "(" + domain_.predicates[atom.predicate.index()].name +
         joined(atom.args, [&](const pddl::Term& t) { return term(t); }) + ")";
}

std::string PddlPrinter::fluent(const pddl::FunctionTerm& fluent) const {
  return "(" + domain_.functions[fluent.function.index()].name +
         joined(fluent.args, [&](const pddl::Term& t) { return term(t); }) + ")";
}

std::string PddlPrinter::numeric(const NumericExpr& expr) const {
  switch (expr.kind) {
    case NumericExpr::Kind::kNumber: return expr.number.text;
    case NumericExpr::Kind::kFluent: return fluent(expr.fluent);
    case NumericExpr::Kind::kDuration: return "?duration";
    case NumericExpr::Kind::kTotalTime: return "(total-time)";
    case NumericExpr::Kind::kContinuousTime: return "#t";
    default:
      return std::string("(") + pddl::to_string(expr.kind) +
             joined(expr.args, [&](const NumericExpr& e) { return numeric(e); }) + ")";
  }
}

std::string PddlPrinter::variable_list(const std::vector<pddl::VariableId>& variables) const {
  std::string text = "(";
  for (std::size_t i = 0; i < variables.size(); ++i) {
    const pddl::TypedName& v = (*variables_)[variables[i].index()];
    text += (i > 0 ? " " : "") + v.name + " - " + domain_.type_name(v.types);
  }
  return text + ")";
}

std::string PddlPrinter::condition(const Condition& c) const {
  auto children = [&] { return joined(c.children, [&](const Condition& x) { return condition(x); }); };
  switch (c.kind) {
    case Condition::Kind::kAnd: return "(and" + children() + ")";
    case Condition::Kind::kOr: return "(or" + children() + ")";
    case Condition::Kind::kNot: return "(not" + children() + ")";
    case Condition::Kind::kImply: return "(imply" + children() + ")";
    case Condition::Kind::kExists: return "(exists " + variable_list(c.variables) + children() + ")";
    case Condition::Kind::kForall: return "(forall " + variable_list(c.variables) + children() + ")";
    case Condition::Kind::kAtom: return atom(c.atom);
    case Condition::Kind::kEquals: return "(= " + term(c.terms[0]) + " " + term(c.terms[1]) + ")";
    case Condition::Kind::kCompare:
      return std::string("(") + pddl::to_string(c.comparison) + " " + numeric(c.operands[0]) + " " +
             numeric(c.operands[1]) + ")";
    case Condition::Kind::kTimed: return std::string("(") + pddl::to_string(c.time) + children() + ")";
  }
  return "?";
}

std::string PddlPrinter::effect(const Effect& e) const {
  auto children = [&] { return joined(e.children, [&](const Effect& x) { return effect(x); }); };
  switch (e.kind) {
    case Effect::Kind::kAnd: return "(and" + children() + ")";
    case Effect::Kind::kAdd: return atom(e.atom);
    case Effect::Kind::kDelete: return "(not " + atom(e.atom) + ")";
    case Effect::Kind::kForall: return "(forall " + variable_list(e.variables) + children() + ")";
    case Effect::Kind::kWhen: return "(when " + condition(e.condition) + children() + ")";
    case Effect::Kind::kNumeric:
      return std::string("(") + pddl::to_string(e.op) + " " + fluent(e.fluent) + " " + numeric(e.value) + ")";
    case Effect::Kind::kTimed: return std::string("(") + pddl::to_string(e.time) + children() + ")";
  }
  return "?";
}

}  // namespace dartplan::io
