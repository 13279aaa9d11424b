#include <cstdlib>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "dartplan/pddl/errors.hpp"
#include "dartplan/pddl/parser.hpp"
#include "definition.hpp"
#include "forms.hpp"
#include "formula_parser.hpp"

namespace dartplan::pddl {

namespace {

// A key naming one ground fluent, to find a second assignment to it.
std::string fluent_key(const FunctionTerm& fluent) {
  std::string key = std::to_string(fluent.function.index());
  for (const Term& arg : fluent.args) key += "," + std::to_string(arg.id);
  return key;
}

// Reads a problem. Where its sections come in the standard order (':domain', then perhaps
// ':requirements', then ':objects', then ':init'), each is read as soon as it closes, and the
// objects and ':init' facts one at a time as they end, so a large problem never exists as one
// tree (a 48 MB problem took 1.3 GB with its tree); in any other order, from the tree.
class ProblemReader : public SExprVisitor {
 public:
  ProblemReader(const Domain& domain, std::shared_ptr<const SourceFile> file) : domain_(domain) {
    problem_.source = std::move(file);
  }

  Problem read() {
    const SExpr root = read_sexpr(*problem_.source, this);
    const Definition definition = read_definition(root, "problem");
    problem_.name = definition.name;

    const SExpr* domain_section = nullptr;
    const SExpr* requirements = nullptr;
    const SExpr* objects = nullptr;
    const SExpr* init = nullptr;
    const SExpr* goal = nullptr;
    const SExpr* metric = nullptr;
    for (const SExpr* section : definition.sections) {
      const std::string& key = (*section)[0].atom;
      if (key == ":domain") expect_first(domain_section, *section);
      else if (key == ":requirements") expect_first(requirements, *section);
      else if (key == ":objects") expect_first(objects, *section);
      else if (key == ":init") expect_first(init, *section);
      else if (key == ":goal") expect_first(goal, *section);
      else if (key == ":metric") expect_first(metric, *section);
      else if (key == ":constraints") throw UnsupportedFeature(section->loc, "state-trajectory constraints (PDDL 3 ':constraints') are not supported");
      else if (key == ":length") throw UnsupportedFeature(section->loc, "':length' (PDDL 1.2 plan length bounds) is not supported");
      else throw SyntaxError(section->loc, "unknown problem section '" + key + "'");
    }
    if (domain_section == nullptr) throw SyntaxError(root.loc, "the problem has no '(:domain NAME)' section");
    // A section read early is the first of its kind: a second one has been refused above.
    if (!domain_read_) read_domain_name(*domain_section);
    if (requirements != nullptr && !requirements_read_) read_requirements(*requirements, problem_.requirements);
    if (!objects_declared_) declare_objects_of(objects);
    if (init != nullptr) {
      for (std::size_t i = 1; i < init->size(); ++i) read_init_item((*init)[i]);
    }
    if (goal == nullptr) throw SyntaxError(root.close_loc, "the problem has no ':goal'");
    read_goal(*goal);
    if (metric != nullptr) read_metric(*metric);
    return std::move(problem_);
  }

  // The sections read while reading, where they come in the standard order (they stay in the
  // tree, so that read() still sees a second one of a kind).
  void section_done(const SExpr& top, const SExpr& section) override {
    if (top.size() < 2) return;  // the '(problem NAME)' header itself
    if (!streaming_ || !is_problem_header(top) || !section.is_list || section.items.empty()) {
      streaming_ = false;
      return;
    }
    const SExpr& head = section[0];
    if (head.is_atom(":domain") && stage_ == Stage::kNone) {
      read_domain_name(section);
      domain_read_ = true;
      stage_ = Stage::kDomain;
    } else if (head.is_atom(":requirements") && stage_ == Stage::kDomain) {
      read_requirements(section, problem_.requirements);
      requirements_read_ = true;
      stage_ = Stage::kRequirements;
    } else if (head.is_atom(":objects") && (stage_ == Stage::kDomain || stage_ == Stage::kRequirements)) {
      declare_constants();  // an empty '(:objects)'
      stage_ = Stage::kObjects;
    } else if (head.is_atom(":objects") && stage_ == Stage::kObjectsOpen) {
      if (dash_) throw SyntaxError(dash_->loc, "expected a type after '-'");
      streamed_objects_->type(nullptr);  // the names after the last type are objects
      stage_ = Stage::kObjects;
    } else if (!(head.is_atom(":init") && stage_ == Stage::kObjects)) {
      streaming_ = false;  // out of the standard order: the rest from the tree
    }
  }

  bool take_item(const SExpr& top, const SExpr& section, SExpr& item) override {
    if (!streaming_ || section.items.empty() || !is_problem_header(top)) return false;
    if (section[0].is_atom(":objects") &&
        (stage_ == Stage::kDomain || stage_ == Stage::kRequirements || stage_ == Stage::kObjectsOpen)) {
      take_object(std::move(item));
      return true;
    }
    if (section[0].is_atom(":init") && stage_ == Stage::kObjects) {
      read_init_item(item);
      return true;
    }
    return false;
  }

 private:
  enum class Stage { kNone, kDomain, kRequirements, kObjectsOpen, kObjects };

  // An item of ':objects' as it comes (the typed list of forms::split_typed_list): names are
  // declared at once and typed when their '- type' arrives.
  void take_object(SExpr item) {
    if (!streamed_objects_) {
      declare_constants();
      streamed_objects_.emplace(domain_, problem_.objects, problem_.object_index, "an object name");
      stage_ = Stage::kObjectsOpen;
    }
    if (dash_) {
      dash_.reset();
      streamed_objects_->type(&item);
    } else if (item.is_atom("-")) {
      if (!streamed_objects_->untyped()) throw SyntaxError(item.loc, "'-' with nothing before it to type");
      dash_ = std::move(item);
    } else {
      streamed_objects_->name(item);
    }
  }

  static bool is_problem_header(const SExpr& top) {
    return top.size() >= 2 && top[0].is_atom("define") && top[1].is_list && top[1].size() == 2 &&
           top[1][0].is_atom("problem") && top[1][1].is_atom();
  }

  void read_domain_name(const SExpr& section) {
    forms::expect_size(section, 2, "':domain'");
    problem_.domain_name = forms::expect_name(section[1], "a domain name");
    problem_.domain_name_loc = section[1].loc;
    if (problem_.domain_name != domain_.name) {
      throw DomainMismatch(section[1].loc, "the problem is for domain '" + problem_.domain_name +
                                               "' but the domain file defines '" + domain_.name + "'");
    }
  }

  void declare_constants() {
    objects_declared_ = true;
    for (std::size_t i = 0; i < domain_.constants.size(); ++i) {
      problem_.objects.push_back(domain_.constants[i]);
      problem_.object_index.insert(domain_.constants[i].name, ObjectId{i});
    }
    problem_.num_constants = domain_.constants.size();
  }

  // The domain's constants, then the section's objects (if any).
  void declare_objects_of(const SExpr* objects) {
    declare_constants();
    if (objects != nullptr) {
      declare_objects(domain_, forms::split_typed_list(*objects, 1), problem_.objects, problem_.object_index,
                      "an object name");
    }
  }

  void read_init_item(const SExpr& form) {
    if (!init_parser_) init_parser_.emplace(domain_, problem_.object_index, problem_.objects, no_variables_, FormulaSite::kInit);
    FormulaParser& parser = *init_parser_;
    const SExpr& item = forms::expect_list(form, "an initial fact such as '(p a)'");
    if (item.has_head("=")) {
      forms::expect_size(item, 3, "'='");
      NumericInit value;
      value.loc = item.loc;
      value.fluent = parser.function_term(item[1]);
      if (item[2].is_atom() && forms::is_name(item[2].atom) && problem_.object_index.find(item[2].atom)) {
        throw UnsupportedFeature(item[2].loc, "object fluents (PDDL 3.1) are not supported");
      }
      forms::expect_number(item[2], "a number");
      value.value = Number{item[2].atom, std::strtod(item[2].atom.c_str(), nullptr)};
      const auto [it, fresh] = assigned_.emplace(fluent_key(value.fluent), problem_.init_values.size());
      if (!fresh) {
        throw DuplicateDeclaration(item.loc, "this fluent is given a value twice (first at line " +
                                                 std::to_string(problem_.init_values[it->second].loc.line) + ")");
      }
      problem_.init_values.push_back(std::move(value));
    } else if (item.has_head("at") && item.size() == 3 && item[1].is_atom() && forms::is_number(item[1].atom)) {
      TimedLiteral literal;
      literal.loc = item.loc;
      literal.time = Number{item[1].atom, std::strtod(item[1].atom.c_str(), nullptr)};
      if (literal.time.value < 0) throw SyntaxError(item[1].loc, "a timed initial literal cannot happen before time 0");
      const SExpr* atom_form = &item[2];
      if (atom_form->has_head("not")) {
        forms::expect_size(*atom_form, 2, "'not'");
        literal.positive = false;
        atom_form = &(*atom_form)[1];
      }
      literal.atom = parser.atom(*atom_form);
      problem_.timed_literals.push_back(std::move(literal));
    } else if (item.has_head("not")) {
      throw SyntaxError(item.loc, "a negative literal in ':init' (the initial state lists only what is true)");
    } else {
      problem_.init_facts.push_back(parser.atom(item));
    }
  }

  void read_goal(const SExpr& section) {
    forms::expect_size(section, 2, "':goal'");
    FormulaParser parser(domain_, problem_.object_index, problem_.objects, problem_.goal_variables,
                         FormulaSite::kGoal);
    problem_.goal = parser.condition(section[1]);
  }

  void read_metric(const SExpr& section) {
    forms::expect_size(section, 3, "':metric'");
    Metric metric;
    metric.loc = section.loc;
    if (section[1].is_atom("minimize") || section[1].is_atom("maximize")) {
      metric.minimize = section[1].is_atom("minimize");
    } else {
      throw SyntaxError(section[1].loc, "expected 'minimize' or 'maximize' but found " + forms::describe(section[1]));
    }
    std::vector<TypedName> no_variables;
    FormulaParser parser(domain_, problem_.object_index, problem_.objects, no_variables, FormulaSite::kMetric);
    metric.expression = parser.numeric(section[2]);
    problem_.metric = std::move(metric);
  }

  const Domain& domain_;
  Problem problem_;
  bool streaming_ = true;
  Stage stage_ = Stage::kNone;
  bool domain_read_ = false;
  bool requirements_read_ = false;
  bool objects_declared_ = false;
  std::optional<ObjectDeclarations> streamed_objects_;  // ':objects' read as it comes
  std::optional<SExpr> dash_;                          // a '-' waiting for its type
  std::vector<TypedName> no_variables_;
  std::optional<FormulaParser> init_parser_;
  std::unordered_map<std::string, std::size_t> assigned_;  // fluents given a value, by fluent_key
};

}  // namespace

Problem parse_problem(const Domain& domain, std::shared_ptr<const SourceFile> file) {
  return ProblemReader(domain, std::move(file)).read();
}

Problem parse_problem_file(const Domain& domain, const std::string& path) {
  return parse_problem(domain, SourceFile::load(path));
}

Problem parse_problem_text(const Domain& domain, const std::string& text, const std::string& name) {
  return parse_problem(domain, SourceFile::from_string(name, text));
}

}  // namespace dartplan::pddl
