#include "formula_parser.hpp"

#include <algorithm>
#include <cstdlib>
#include <optional>
#include <string>

#include "dartplan/pddl/errors.hpp"

namespace dartplan::pddl {

using forms::describe;
using forms::expect_list;
using forms::expect_size;

namespace {

std::string arguments(std::size_t n) { return std::to_string(n) + (n == 1 ? " argument" : " arguments"); }

std::optional<Comparison> comparison_of(const std::string& head) {
  if (head == "<") return Comparison::kLess;
  if (head == "<=") return Comparison::kLessEqual;
  if (head == "=") return Comparison::kEqual;
  if (head == ">=") return Comparison::kGreaterEqual;
  if (head == ">") return Comparison::kGreater;
  return std::nullopt;
}

std::optional<AssignOp> assign_op_of(const std::string& head) {
  if (head == "assign") return AssignOp::kAssign;
  if (head == "increase") return AssignOp::kIncrease;
  if (head == "decrease") return AssignOp::kDecrease;
  if (head == "scale-up") return AssignOp::kScaleUp;
  if (head == "scale-down") return AssignOp::kScaleDown;
  return std::nullopt;
}

Comparison mirrored(Comparison comparison) {
  switch (comparison) {
    case Comparison::kLess: return Comparison::kGreater;
    case Comparison::kLessEqual: return Comparison::kGreaterEqual;
    case Comparison::kGreaterEqual: return Comparison::kLessEqual;
    case Comparison::kGreater: return Comparison::kLess;
    case Comparison::kEqual: return Comparison::kEqual;
  }
  return comparison;
}

bool uses_continuous_time(const NumericExpr& expr) {
  if (expr.kind == NumericExpr::Kind::kContinuousTime) return true;
  for (const NumericExpr& arg : expr.args) {
    if (uses_continuous_time(arg)) return true;
  }
  return false;
}

const SExpr& head_of(const SExpr& form, const char* what) {
  if (form.items.empty() || form.items.front().is_list) {
    throw SyntaxError(form.loc, std::string("expected ") + what + " but found " + describe(form));
  }
  return form.items.front();
}

}  // namespace

std::vector<TypeId> resolve_type(const Domain& domain, const SExpr* type_form) {
  if (type_form == nullptr) return {kObjectType};
  auto resolve_one = [&](const SExpr& name_form) {
    const std::string& name = forms::expect_name(name_form, "a type name");
    const auto id = domain.type_index.find(name);
    if (!id) throw UndefinedType(name_form.loc, "undefined type '" + name + "'");
    return *id;
  };
  if (type_form->is_atom()) return {resolve_one(*type_form)};
  if (!type_form->has_head("either") || type_form->size() < 2) {
    throw SyntaxError(type_form->loc, "expected a type name or '(either type ...)' but found " +
                                          describe(*type_form));
  }
  std::vector<TypeId> types;
  for (std::size_t i = 1; i < type_form->size(); ++i) types.push_back(resolve_one((*type_form)[i]));
  return types;
}

void declare_objects(const Domain& domain, const std::vector<forms::TypedItem>& items,
                     std::vector<TypedName>& objects, NameIndex<ObjectId>& index, const char* what) {
  ObjectDeclarations declarations(domain, objects, index, what);
  for (const forms::TypedItem& item : items) {
    declarations.name(*item.item);
    declarations.type(item.type);
  }
}

void ObjectDeclarations::name(const SExpr& item) {
  const std::string& name = forms::expect_name(item, what_);
  if (const auto existing = index_.find(name)) {
    pending_.push_back({*existing, true, item.loc});
    return;
  }
  const ObjectId id{objects_.size()};
  index_.insert(name, id);
  objects_.push_back(TypedName{name, {}, item.loc});
  pending_.push_back({id, false, item.loc});
}

void ObjectDeclarations::type(const SExpr* type_form) {
  if (pending_.empty()) return;
  const std::vector<TypeId> types = resolve_type(domain_, type_form);
  for (const Pending& p : pending_) {
    TypedName& object = objects_[p.id.index()];
    if (!p.again) {
      object.types = types;
      continue;
    }
    // Declared again with another type: the object has both (IPC 2011 machine shop does this).
    bool added = false;
    for (const TypeId type : types) {
      if (std::find(object.types.begin(), object.types.end(), type) == object.types.end()) {
        object.types.push_back(type);
        added = true;
      }
    }
    if (!added) {
      const SourceLoc& where = object.loc;
      throw DuplicateDeclaration(p.loc, "'" + object.name + "' is declared twice with the same type (first at " +
                                            (where.file ? where.file->path + ":" : "") + std::to_string(where.line) +
                                            ":" + std::to_string(where.col) + ")");
    }
  }
  pending_.clear();
}

FormulaParser::FormulaParser(const Domain& domain, const NameIndex<ObjectId>& object_index,
                             const std::vector<TypedName>& objects,
                             std::vector<TypedName>& variables, FormulaSite site)
    : domain_(domain), object_index_(object_index), objects_(objects), variables_(variables), site_(site) {}

std::vector<VariableId> FormulaParser::declare_variables(const SExpr& list, std::size_t first) {
  std::vector<VariableId> ids;
  const std::size_t scope_start = scope_.size();
  for (const forms::TypedItem& item : forms::split_typed_list(list, first)) {
    const std::string& name = forms::expect_variable(*item.item, "a variable such as '?x'");
    for (std::size_t i = scope_start; i < scope_.size(); ++i) {
      if (scope_[i].first == name) {
        throw DuplicateDeclaration(item.item->loc, "variable '" + name + "' is declared twice");
      }
    }
    if (name == "?duration" && site_ == FormulaSite::kDurativeAction) {
      throw DuplicateDeclaration(item.item->loc, "'?duration' is the duration of the action and cannot be declared");
    }
    const VariableId id{variables_.size()};
    variables_.push_back(TypedName{name, resolve_type(domain_, item.type), item.item->loc});
    scope_.emplace_back(name, id);
    ids.push_back(id);
  }
  return ids;
}

// ---- conditions ---------------------------------------------------------------------------

std::optional<TimeSpec> FormulaParser::time_of(const SExpr& form) {
  if (!form.is_list || form.size() != 3 || !form[2].is_list) return std::nullopt;
  if (form[0].is_atom("at") && form[1].is_atom("start")) return TimeSpec::kAtStart;
  if (form[0].is_atom("at") && form[1].is_atom("end")) return TimeSpec::kAtEnd;
  if (form[0].is_atom("over") && form[1].is_atom("all")) return TimeSpec::kOverAll;
  return std::nullopt;
}

Condition FormulaParser::condition(const SExpr& form) {
  expect_list(form, "a condition");
  Condition result;
  result.loc = form.loc;
  if (form.items.empty()) return result;  // () is the empty conjunction
  const std::string& head = head_of(form, "a condition").atom;

  if (head == "and" || head == "or") {
    result.kind = head == "and" ? Condition::Kind::kAnd : Condition::Kind::kOr;
    for (std::size_t i = 1; i < form.size(); ++i) result.children.push_back(condition(form[i]));
    return result;
  }
  if (head == "not") {
    expect_size(form, 2, "'not'");
    result.kind = Condition::Kind::kNot;
    result.children.push_back(condition(form[1]));
    return result;
  }
  if (head == "imply") {
    expect_size(form, 3, "'imply'");
    result.kind = Condition::Kind::kImply;
    result.children.push_back(condition(form[1]));
    result.children.push_back(condition(form[2]));
    return result;
  }
  if (head == "exists") return quantified_condition(form, Condition::Kind::kExists);
  if (head == "forall") return quantified_condition(form, Condition::Kind::kForall);
  if (head == "preference") {
    throw UnsupportedFeature(form.loc, "preferences (PDDL 3) are not supported");
  }
  if (const auto time = time_of(form)) return timed_condition(form, *time);
  if (const auto cmp = comparison_of(head)) return comparison(form, *cmp);
  result.kind = Condition::Kind::kAtom;
  result.atom = atom(form);
  return leaf_condition(std::move(result));
}

Condition FormulaParser::quantified_condition(const SExpr& form, Condition::Kind kind) {
  const char* what = kind == Condition::Kind::kExists ? "'exists'" : "'forall'";
  expect_size(form, 3, what);
  expect_list(form[1], "a list of variables");
  const std::size_t scope_size = scope_.size();
  Condition result;
  result.kind = kind;
  result.loc = form.loc;
  result.variables = declare_variables(form[1], 0);
  result.children.push_back(condition(form[2]));
  scope_.resize(scope_size);
  return result;
}

void FormulaParser::enter_timed(const SExpr& form, TimeSpec time) {
  if (site_ != FormulaSite::kDurativeAction) {
    throw MisplacedConstruct(form.loc, std::string("'") + to_string(time) +
                                           "' is only allowed in a durative action");
  }
  if (in_timed_) throw MisplacedConstruct(form.loc, std::string("'") + to_string(time) + "' inside another time specifier");
  in_timed_ = true;
  current_time_ = time;
}

Condition FormulaParser::timed_condition(const SExpr& form, TimeSpec time) {
  enter_timed(form, time);
  Condition result;
  result.kind = Condition::Kind::kTimed;
  result.loc = form.loc;
  result.time = time;
  result.children.push_back(condition(form[2]));
  in_timed_ = false;
  return result;
}

bool FormulaParser::is_term_form(const SExpr& form) const {
  if (form.is_list) return false;
  if (forms::is_variable(form.atom)) return form.atom != "?duration" || site_ != FormulaSite::kDurativeAction;
  if (!forms::is_name(form.atom)) return false;
  const auto function = domain_.function_index.find(form.atom);
  return !(function && domain_.functions[function->index()].params.empty() &&
           !object_index_.find(form.atom));
}

Condition FormulaParser::comparison(const SExpr& form, Comparison cmp) {
  expect_size(form, 3, ("'" + form[0].atom + "'").c_str());
  Condition result;
  result.loc = form.loc;
  if (cmp == Comparison::kEqual && is_term_form(form[1]) && is_term_form(form[2])) {
    result.kind = Condition::Kind::kEquals;
    result.terms.push_back(term(form[1]));
    result.terms.push_back(term(form[2]));
  } else {
    result.kind = Condition::Kind::kCompare;
    result.comparison = cmp;
    result.operands.push_back(numeric(form[1]));
    result.operands.push_back(numeric(form[2]));
  }
  return leaf_condition(std::move(result));
}

Condition FormulaParser::leaf_condition(Condition condition) {
  if (site_ == FormulaSite::kDurativeAction && !in_timed_) {
    throw MisplacedConstruct(condition.loc,
                             "a condition of a durative action must stand inside 'at start', "
                             "'over all' or 'at end'");
  }
  return condition;
}

// ---- effects ------------------------------------------------------------------------------

Effect FormulaParser::effect(const SExpr& form) {
  expect_list(form, "an effect");
  Effect result;
  result.loc = form.loc;
  if (form.items.empty()) return result;
  const std::string& head = head_of(form, "an effect").atom;

  if (head == "and") {
    for (std::size_t i = 1; i < form.size(); ++i) result.children.push_back(effect(form[i]));
    return result;
  }
  if (head == "not") {
    expect_size(form, 2, "'not'");
    expect_list(form[1], "an atom to delete");
    result.kind = Effect::Kind::kDelete;
    result.atom = atom(form[1]);
    return leaf_effect(std::move(result));
  }
  if (head == "forall") {
    expect_size(form, 3, "'forall'");
    expect_list(form[1], "a list of variables");
    const std::size_t scope_size = scope_.size();
    result.kind = Effect::Kind::kForall;
    result.variables = declare_variables(form[1], 0);
    result.children.push_back(effect(form[2]));
    scope_.resize(scope_size);
    return result;
  }
  if (head == "when") {
    expect_size(form, 3, "'when'");
    result.kind = Effect::Kind::kWhen;
    if (in_timed_) {
      // (at end (when c e)): the condition is read at the time the effect happens.
      result.condition.kind = Condition::Kind::kTimed;
      result.condition.loc = form[1].loc;
      result.condition.time = current_time_;
      result.condition.children.push_back(condition(form[1]));
    } else {
      result.condition = condition(form[1]);
    }
    result.children.push_back(effect(form[2]));
    return result;
  }
  if (head == "preference") throw UnsupportedFeature(form.loc, "preferences (PDDL 3) are not supported");
  if (const auto op = assign_op_of(head)) return numeric_effect(form, *op);
  if (const auto time = time_of(form)) return timed_effect(form, *time);
  result.kind = Effect::Kind::kAdd;
  result.atom = atom(form);
  return leaf_effect(std::move(result));
}

Effect FormulaParser::timed_effect(const SExpr& form, TimeSpec time) {
  if (time == TimeSpec::kOverAll && site_ == FormulaSite::kDurativeAction) {
    throw MisplacedConstruct(form.loc, "'over all' is not allowed in an effect");
  }
  enter_timed(form, time);
  Effect result;
  result.kind = Effect::Kind::kTimed;
  result.loc = form.loc;
  result.time = time;
  result.children.push_back(effect(form[2]));
  in_timed_ = false;
  return result;
}

Effect FormulaParser::numeric_effect(const SExpr& form, AssignOp op) {
  expect_size(form, 3, ("'" + form[0].atom + "'").c_str());
  Effect result;
  result.kind = Effect::Kind::kNumeric;
  result.loc = form.loc;
  result.op = op;
  result.fluent = function_term(form[1]);
  const bool continuous = site_ == FormulaSite::kDurativeAction && !in_timed_;
  continuous_allowed_ = continuous;
  result.value = numeric(form[2]);
  continuous_allowed_ = false;
  if (continuous) {
    if (!uses_continuous_time(result.value)) {
      throw MisplacedConstruct(form.loc, "an effect of a durative action must stand inside 'at start' "
                                         "or 'at end', unless it is continuous (uses #t)");
    }
    if (op != AssignOp::kIncrease && op != AssignOp::kDecrease) {
      throw MisplacedConstruct(form.loc, "a continuous effect must be 'increase' or 'decrease'");
    }
    return result;
  }
  return leaf_effect(std::move(result));
}

Effect FormulaParser::leaf_effect(Effect effect) {
  if (site_ == FormulaSite::kDurativeAction && !in_timed_) {
    throw MisplacedConstruct(effect.loc,
                             "an effect of a durative action must stand inside 'at start' or 'at end'");
  }
  return effect;
}

// ---- durations ----------------------------------------------------------------------------

std::vector<DurationConstraint> FormulaParser::duration(const SExpr& form) {
  std::vector<DurationConstraint> result;
  duration_constraints(form, TimeSpec::kAtStart, result);
  return result;
}

void FormulaParser::duration_constraints(const SExpr& form, TimeSpec time,
                                         std::vector<DurationConstraint>& out) {
  expect_list(form, "a duration constraint such as '(= ?duration 5)'");
  if (form.items.empty()) return;
  const std::string& head = head_of(form, "a duration constraint").atom;
  if (head == "and") {
    for (std::size_t i = 1; i < form.size(); ++i) duration_constraints(form[i], time, out);
    return;
  }
  if (const auto at = time_of(form); at && *at != TimeSpec::kOverAll) {
    duration_constraints(form[2], *at, out);
    return;
  }
  const auto cmp = comparison_of(head);
  if (!cmp || *cmp == Comparison::kLess || *cmp == Comparison::kGreater) {
    throw SyntaxError(form.loc, "expected a duration constraint '(= ?duration ...)', '(<= ?duration ...)' "
                                "or '(>= ?duration ...)' but found " + describe(form));
  }
  expect_size(form, 3, ("'" + head + "'").c_str());
  DurationConstraint constraint;
  constraint.loc = form.loc;
  constraint.time = time;
  if (form[1].is_atom("?duration")) {
    constraint.comparison = *cmp;
    constraint.value = numeric(form[2]);
  } else if (form[2].is_atom("?duration")) {
    constraint.comparison = mirrored(*cmp);
    constraint.value = numeric(form[1]);
  } else {
    throw SyntaxError(form.loc, "a duration constraint must compare '?duration' with a value");
  }
  out.push_back(std::move(constraint));
}

// ---- numeric expressions ------------------------------------------------------------------

NumericExpr FormulaParser::numeric(const SExpr& form) {
  NumericExpr result;
  result.loc = form.loc;
  if (form.is_atom()) {
    const std::string& text = form.atom;
    if (forms::is_number(text)) {
      result.kind = NumericExpr::Kind::kNumber;
      result.number = Number{text, std::strtod(text.c_str(), nullptr)};
      return result;
    }
    if (text == "?duration") {
      if (site_ != FormulaSite::kDurativeAction) {
        throw MisplacedConstruct(form.loc, "'?duration' is only defined inside a durative action");
      }
      result.kind = NumericExpr::Kind::kDuration;
      return result;
    }
    if (text == "#t") {
      if (!continuous_allowed_) {
        throw MisplacedConstruct(form.loc, "'#t' is only allowed in a continuous effect of a durative action");
      }
      result.kind = NumericExpr::Kind::kContinuousTime;
      return result;
    }
    if (text == "total-time" && site_ == FormulaSite::kMetric) {
      result.kind = NumericExpr::Kind::kTotalTime;
      return result;
    }
    if (forms::is_name(text) && domain_.function_index.find(text)) {
      result.kind = NumericExpr::Kind::kFluent;
      result.fluent = function_term(form);
      return result;
    }
    throw SyntaxError(form.loc, "expected a numeric expression but found '" + text + "'");
  }

  const std::string& head = head_of(form, "a numeric expression").atom;
  if (head == "+") return arithmetic(form, NumericExpr::Kind::kAdd);
  if (head == "*") return arithmetic(form, NumericExpr::Kind::kMultiply);
  if (head == "/") return arithmetic(form, NumericExpr::Kind::kDivide);
  if (head == "-") {
    return arithmetic(form, form.size() == 2 ? NumericExpr::Kind::kNegate : NumericExpr::Kind::kSubtract);
  }
  if (head == "total-time" && site_ == FormulaSite::kMetric) {
    expect_size(form, 1, "'total-time'");
    result.kind = NumericExpr::Kind::kTotalTime;
    return result;
  }
  if (head == "is-violated") throw UnsupportedFeature(form.loc, "preferences (PDDL 3, 'is-violated') are not supported");
  result.kind = NumericExpr::Kind::kFluent;
  result.fluent = function_term(form);
  return result;
}

NumericExpr FormulaParser::arithmetic(const SExpr& form, NumericExpr::Kind kind) {
  const std::size_t operands = form.size() - 1;
  const bool binary = kind == NumericExpr::Kind::kSubtract || kind == NumericExpr::Kind::kDivide;
  if (binary) expect_size(form, 3, ("'" + form[0].atom + "'").c_str());
  if (!binary && kind != NumericExpr::Kind::kNegate && operands < 2) {
    throw SyntaxError(form.close_loc, "'" + form[0].atom + "' takes at least 2 arguments, given " +
                                          std::to_string(operands));
  }
  if (kind == NumericExpr::Kind::kNegate && operands != 1) {
    throw SyntaxError(form.loc, "'-' takes 1 or 2 arguments");
  }
  NumericExpr result;
  result.kind = kind;
  result.loc = form.loc;
  for (std::size_t i = 1; i < form.size(); ++i) result.args.push_back(numeric(form[i]));
  return result;
}

FunctionTerm FormulaParser::function_term(const SExpr& form) {
  const SExpr& name_form = form.is_list ? head_of(form, "a function term") : form;
  const std::string& name = forms::expect_name(name_form, "a function name");
  const auto id = domain_.function_index.find(name);
  if (!id) {
    const std::string hint = domain_.predicate_index.find(name) ? " ('" + name + "' is a predicate)" : "";
    throw UndefinedFunction(name_form.loc, "undefined function '" + name + "'" + hint);
  }
  FunctionTerm result;
  result.function = *id;
  result.loc = form.loc;
  if (form.is_list) {
    for (std::size_t i = 1; i < form.size(); ++i) result.args.push_back(term(form[i]));
  }
  check_arguments(domain_.functions[id->index()].params, result.args, form, "function '" + name + "'");
  return result;
}

// ---- atoms and terms ----------------------------------------------------------------------

Atom FormulaParser::atom(const SExpr& form) {
  expect_list(form, "an atom such as '(p a b)'");
  const std::string& name = forms::expect_name(head_of(form, "an atom"), "a predicate name");
  const auto id = domain_.predicate_index.find(name);
  if (!id) {
    const std::string hint = domain_.function_index.find(name) ? " ('" + name + "' is a function)" : "";
    throw UndefinedPredicate(form[0].loc, "undefined predicate '" + name + "'" + hint);
  }
  Atom result;
  result.predicate = *id;
  result.loc = form.loc;
  for (std::size_t i = 1; i < form.size(); ++i) result.args.push_back(term(form[i]));
  check_arguments(domain_.predicates[id->index()].params, result.args, form, "predicate '" + name + "'");
  return result;
}

Term FormulaParser::term(const SExpr& form) {
  if (form.is_list) throw SyntaxError(form.loc, "expected an object or a variable but found " + describe(form));
  const std::string& text = form.atom;
  if (forms::is_variable(text)) {
    if (site_ == FormulaSite::kInit || site_ == FormulaSite::kMetric) {
      throw SyntaxError(form.loc, "variable '" + text + "' in a ground expression");
    }
    for (auto it = scope_.rbegin(); it != scope_.rend(); ++it) {
      if (it->first == text) return Term::variable(it->second);
    }
    if (text == "?duration" && site_ == FormulaSite::kDurativeAction) {
      throw SyntaxError(form.loc, "'?duration' is a number, not an object");
    }
    throw UndefinedVariable(form.loc, "undefined variable '" + text + "'");
  }
  if (!forms::is_name(text)) throw SyntaxError(form.loc, "expected an object or a variable but found '" + text + "'");
  const auto id = object_index_.find(text);
  if (!id) throw UndefinedObject(form.loc, "undefined object or constant '" + text + "'");
  return Term::object(*id);
}

const std::vector<TypeId>& FormulaParser::types_of(const Term& term) const {
  return term.is_variable() ? variables_[term.id].types : objects_[term.id].types;
}

void FormulaParser::check_arguments(const std::vector<TypedName>& params, const std::vector<Term>& args,
                                    const SExpr& form, const std::string& what) {
  if (params.size() != args.size()) {
    throw ArityMismatch(form.loc, what + " takes " + arguments(params.size()) + " but is given " +
                                      std::to_string(args.size()));
  }
  for (std::size_t i = 0; i < args.size(); ++i) {
    const Term& arg = args[i];
    const std::vector<TypeId>& actual = types_of(arg);
    // A variable fits if some object could be of both types; an object fits if one of the types
    // it has (objects may have several) is a subtype of the parameter's.
    const bool fits = arg.is_variable() ? domain_.types_overlap(actual, params[i].types)
                                        : domain_.has_subtype(actual, params[i].types);
    if (!fits) {
      const std::string& name = arg.is_variable() ? variables_[arg.id].name : objects_[arg.id].name;
      throw TypeMismatch(form.is_list ? form[i + 1].loc : form.loc, "argument " + std::to_string(i + 1) + " of " + what + " is '" + name +
                                      "' of type " + domain_.type_name(actual) + ", but " +
                                      domain_.type_name(params[i].types) + " is expected");
    }
  }
}

}  // namespace dartplan::pddl
