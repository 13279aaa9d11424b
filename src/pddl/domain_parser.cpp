#include <algorithm>
#include <string>
#include <vector>

#include "dartplan/pddl/errors.hpp"
#include "dartplan/pddl/parser.hpp"
#include "definition.hpp"
#include "forms.hpp"
#include "formula_parser.hpp"

namespace dartplan::pddl {

namespace {

std::string where(const SourceLoc& loc) { return std::to_string(loc.line) + ":" + std::to_string(loc.col); }

// Reads one domain file section by section. Declarations (types, constants, predicates,
// functions) are read before any action, whatever their order in the file.
class DomainReader {
 public:
  explicit DomainReader(std::shared_ptr<const SourceFile> file) {
    domain_.source = std::move(file);
    domain_.types.push_back(TypeDecl{"object", {}, {}});
    domain_.type_index.insert("object", kObjectType);
  }

  Domain read() {
    const SExpr root = read_sexpr(*domain_.source);
    const Definition definition = read_definition(root, "domain");
    domain_.name = definition.name;
    domain_.name_loc = definition.name_loc;

    const SExpr* requirements = nullptr;
    const SExpr* types = nullptr;
    const SExpr* constants = nullptr;
    const SExpr* predicates = nullptr;
    const SExpr* functions = nullptr;
    std::vector<const SExpr*> operators;
    for (const SExpr* section : definition.sections) {
      const std::string& key = (*section)[0].atom;
      if (key == ":requirements") expect_first(requirements, *section);
      else if (key == ":types") expect_first(types, *section);
      else if (key == ":constants") expect_first(constants, *section);
      else if (key == ":predicates") expect_first(predicates, *section);
      else if (key == ":functions") expect_first(functions, *section);
      else if (key == ":action" || key == ":durative-action" || key == ":derived") operators.push_back(section);
      else if (key == ":constraints") throw UnsupportedFeature(section->loc, "state-trajectory constraints (PDDL 3 ':constraints') are not supported");
      else if (key == ":extends") throw UnsupportedFeature(section->loc, "':extends' (PDDL 1.2 domain inheritance) is not supported");
      else if (key == ":timeless") throw UnsupportedFeature(section->loc, "':timeless' facts (PDDL 1.2) are not supported");
      else throw SyntaxError(section->loc, "unknown domain section '" + key + "'");
    }
    if (requirements) read_requirements(*requirements, domain_.requirements);
    if (types) read_types(*types);
    if (constants) {
      declare_objects(domain_, forms::split_typed_list(*constants, 1), domain_.constants,
                      domain_.constant_index, "a constant name");
    }
    if (predicates) read_predicates(*predicates);
    if (functions) read_functions(*functions);
    for (const SExpr* section : operators) {
      if ((*section)[0].is_atom(":derived")) read_derived(*section);
      else read_action(*section);
    }
    return std::move(domain_);
  }

 private:
  TypeId declare_type(const std::string& name, const SourceLoc& loc) {
    const TypeId id{domain_.types.size()};
    domain_.types.push_back(TypeDecl{name, {}, loc});
    domain_.type_index.insert(name, id);
    return id;
  }

  // A type listed more than once gets the union of its supertypes: `area - object` and
  // `area - surface` (IPC 2006 storage) make `area` a subtype of both.
  void read_types(const SExpr& section) {
    const auto items = forms::split_typed_list(section, 1);
    std::vector<TypeId> listed;
    std::vector<bool> seen(domain_.types.size(), false);
    for (const forms::TypedItem& item : items) {
      const std::string& name = forms::expect_name(*item.item, "a type name");
      if (name == "object" && item.type == nullptr) {
        listed.push_back(kObjectType);
        continue;
      }
      if (name == "object" || name == "number") {
        throw SyntaxError(item.item->loc, "'" + name + "' is a built-in type and cannot be declared");
      }
      const auto existing = domain_.type_index.find(name);
      listed.push_back(existing ? *existing : declare_type(name, item.item->loc));
    }
    // A supertype named only after '-' is declared by that use, as a subtype of object.
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (listed[i] == kObjectType) continue;
      const SExpr* type = items[i].type;
      std::vector<const SExpr*> names;
      std::vector<TypeId> parents;
      if (type == nullptr) {
        parents.push_back(kObjectType);
      } else if (type->is_atom()) {
        names.push_back(type);
      } else if (type->has_head("either") && type->size() >= 2) {
        for (std::size_t k = 1; k < type->size(); ++k) names.push_back(&(*type)[k]);
      } else {
        throw SyntaxError(type->loc, "expected a type name or '(either type ...)' but found " + forms::describe(*type));
      }
      for (const SExpr* name_form : names) {
        const std::string& name = forms::expect_name(*name_form, "a type name");
        auto id = domain_.type_index.find(name);
        if (!id) {
          id = declare_type(name, name_form->loc);
          domain_.types[id->index()].parents.push_back(kObjectType);
        }
        parents.push_back(*id);
      }
      auto& known = domain_.types[listed[i].index()].parents;
      for (const TypeId parent : parents) {
        if (std::find(known.begin(), known.end(), parent) == known.end()) known.push_back(parent);
      }
    }
    check_type_cycles();
  }

  void check_type_cycles() const {
    // Colours: 0 unvisited, 1 on the current path, 2 done.
    std::vector<int> colour(domain_.types.size(), 0);
    auto visit = [&](auto&& self, TypeId t) -> void {
      colour[t.index()] = 1;
      for (const TypeId parent : domain_.types[t.index()].parents) {
        if (colour[parent.index()] == 1) {
          const TypeDecl& decl = domain_.types[t.index()];
          throw SyntaxError(decl.loc, "type '" + decl.name + "' is its own supertype (the type hierarchy has a cycle)");
        }
        if (colour[parent.index()] == 0) self(self, parent);
      }
      colour[t.index()] = 2;
    };
    for (std::size_t t = 0; t < domain_.types.size(); ++t) {
      if (colour[t] == 0) visit(visit, TypeId{t});
    }
  }

  // `(name ?a ?b - type ...)` of a predicate or function declaration.
  std::vector<TypedName> read_signature(const SExpr& form) {
    std::vector<TypedName> params;
    for (const forms::TypedItem& item : forms::split_typed_list(form, 1)) {
      const std::string& name = forms::expect_variable(*item.item, "a parameter such as '?x'");
      params.push_back(TypedName{name, resolve_type(domain_, item.type), item.item->loc});
    }
    return params;
  }

  void check_new_symbol(const std::string& name, const SourceLoc& loc) const {
    if (const auto p = domain_.predicate_index.find(name)) {
      throw DuplicateDeclaration(loc, "'" + name + "' is already declared as a predicate at " +
                                          where(domain_.predicates[p->index()].loc));
    }
    if (const auto f = domain_.function_index.find(name)) {
      throw DuplicateDeclaration(loc, "'" + name + "' is already declared as a function at " +
                                          where(domain_.functions[f->index()].loc));
    }
  }

  void read_predicates(const SExpr& section) {
    for (std::size_t i = 1; i < section.size(); ++i) {
      const SExpr& form = forms::expect_list(section[i], "a predicate declaration such as '(p ?x - t)'");
      if (form.items.empty()) throw SyntaxError(form.loc, "expected a predicate declaration but found '()'");
      const std::string& name = forms::expect_name(form[0], "a predicate name");
      check_new_symbol(name, form[0].loc);
      domain_.predicate_index.insert(name, PredicateId{domain_.predicates.size()});
      domain_.predicates.push_back(PredicateDecl{name, read_signature(form), form.loc});
    }
  }

  void read_functions(const SExpr& section) {
    for (const forms::TypedItem& item : forms::split_typed_list(section, 1)) {
      const SExpr& form = forms::expect_list(*item.item, "a function declaration such as '(f ?x - t)'");
      if (form.items.empty()) throw SyntaxError(form.loc, "expected a function declaration but found '()'");
      if (item.type != nullptr && !item.type->is_atom("number")) {
        throw UnsupportedFeature(item.type->loc, "object fluents (functions of type other than 'number', "
                                                 "PDDL 3.1) are not supported");
      }
      const std::string& name = forms::expect_name(form[0], "a function name");
      check_new_symbol(name, form[0].loc);
      domain_.function_index.insert(name, FunctionId{domain_.functions.size()});
      domain_.functions.push_back(FunctionDecl{name, read_signature(form), form.loc});
    }
  }

  void read_action(const SExpr& section) {
    const bool durative = section[0].is_atom(":durative-action");
    const char* kind = durative ? "durative action" : "action";
    if (section.size() < 2) throw SyntaxError(section.close_loc, std::string("expected the name of the ") + kind);
    Action action;
    action.name = forms::expect_name(section[1], (std::string("the name of the ") + kind).c_str());
    action.durative = durative;
    action.loc = section.loc;
    for (const Action& other : domain_.actions) {
      if (other.name == action.name) {
        throw DuplicateDeclaration(section[1].loc, "action '" + action.name + "' is declared twice (first at " +
                                                       where(other.loc) + ")");
      }
    }

    const SExpr* parameters = nullptr;
    const SExpr* duration = nullptr;
    const SExpr* condition = nullptr;
    const SExpr* effect = nullptr;
    for (std::size_t i = 2; i < section.size(); i += 2) {
      const SExpr& key = section[i];
      if (key.is_list || !forms::is_keyword(key.atom)) {
        throw SyntaxError(key.loc, "expected a key such as ':parameters' but found " + forms::describe(key));
      }
      if (i + 1 >= section.size()) throw SyntaxError(section.close_loc, "'" + key.atom + "' has no value");
      const SExpr* value = &section[i + 1];
      const SExpr** slot = nullptr;
      if (key.atom == ":parameters") slot = &parameters;
      else if (key.atom == ":duration" && durative) slot = &duration;
      else if (key.atom == ":condition" && durative) slot = &condition;
      else if (key.atom == ":precondition" && !durative) slot = &condition;
      else if (key.atom == ":effect") slot = &effect;
      else {
        const std::string hint = key.atom == ":precondition" ? " (a durative action has ':condition')"
                                 : key.atom == ":condition"  ? " (an action has ':precondition')"
                                 : key.atom == ":duration"   ? " (only a durative action has one)"
                                                             : "";
        throw SyntaxError(key.loc, "unknown key '" + key.atom + "' in " + kind + " '" + action.name + "'" + hint);
      }
      if (*slot != nullptr) throw SyntaxError(key.loc, "'" + key.atom + "' given twice");
      *slot = value;
    }
    if (durative && duration == nullptr) {
      throw SyntaxError(section.loc, "durative action '" + action.name + "' has no ':duration'");
    }

    FormulaParser parser(domain_, domain_.constant_index, domain_.constants, action.variables,
                         durative ? FormulaSite::kDurativeAction : FormulaSite::kAction);
    if (parameters != nullptr) {
      parser.declare_variables(forms::expect_list(*parameters, "a parameter list"), 0);
    }
    action.num_parameters = action.variables.size();
    if (duration != nullptr) action.duration = parser.duration(*duration);
    if (condition != nullptr) action.condition = parser.condition(*condition);
    if (effect != nullptr) action.effect = parser.effect(*effect);
    domain_.actions.push_back(std::move(action));
  }

  void read_derived(const SExpr& section) {
    forms::expect_size(section, 3, "':derived'");
    const SExpr& head = forms::expect_list(section[1], "the derived atom such as '(p ?x - t)'");
    if (head.items.empty()) throw SyntaxError(head.loc, "expected the derived atom but found '()'");
    const std::string& name = forms::expect_name(head[0], "a predicate name");
    const auto predicate = domain_.predicate_index.find(name);
    if (!predicate) throw UndefinedPredicate(head[0].loc, "undefined predicate '" + name + "'");
    DerivedPredicate derived;
    derived.predicate = *predicate;
    derived.loc = section.loc;
    FormulaParser parser(domain_, domain_.constant_index, domain_.constants, derived.variables,
                         FormulaSite::kDerived);
    parser.declare_variables(head, 1);
    derived.num_parameters = derived.variables.size();
    const auto& params = domain_.predicates[predicate->index()].params;
    if (params.size() != derived.num_parameters) {
      throw ArityMismatch(head.loc, "predicate '" + name + "' takes " + std::to_string(params.size()) +
                                        " arguments but the derived rule has " +
                                        std::to_string(derived.num_parameters));
    }
    derived.condition = parser.condition(section[2]);
    domain_.derived.push_back(std::move(derived));
  }

  Domain domain_;
};

}  // namespace

Domain parse_domain(std::shared_ptr<const SourceFile> file) { return DomainReader(std::move(file)).read(); }

Domain parse_domain_file(const std::string& path) { return parse_domain(SourceFile::load(path)); }

Domain parse_domain_text(const std::string& text, const std::string& name) {
  return parse_domain(SourceFile::from_string(name, text));
}

}  // namespace dartplan::pddl
