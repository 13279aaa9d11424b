#include "definition.hpp"

#include <string>

#include "dartplan/pddl/errors.hpp"
#include "forms.hpp"

namespace dartplan::pddl {

Definition read_definition(const SExpr& root, const char* kind) {
  const std::string expected = std::string("'(define (") + kind + " NAME) ...)'";
  if (root.items.empty() || !root[0].is_atom("define")) {
    throw SyntaxError(root.loc, "expected " + expected);
  }
  if (root.size() < 2 || !root[1].is_list || root[1].items.empty() || root[1][0].is_list) {
    throw SyntaxError(root.size() < 2 ? root.close_loc : root[1].loc,
                      "expected '(" + std::string(kind) + " NAME)' after 'define'");
  }
  const SExpr& header = root[1];
  if (!header[0].is_atom(kind)) {
    const bool other = header[0].is_atom("domain") || header[0].is_atom("problem");
    throw SyntaxError(header[0].loc, "expected a " + std::string(kind) + " definition but this file defines " +
                                         (other ? "a " + header[0].atom : "'" + header[0].atom + "'"));
  }
  forms::expect_size(header, 2, ("'(" + std::string(kind) + " NAME)'").c_str());
  Definition definition;
  definition.name = forms::expect_name(header[1], (std::string("a ") + kind + " name").c_str());
  definition.name_loc = header[1].loc;
  for (std::size_t i = 2; i < root.size(); ++i) {
    const SExpr& section = root[i];
    if (!section.is_list || section.items.empty() || section[0].is_list ||
        !forms::is_keyword(section[0].atom)) {
      throw SyntaxError(section.loc, "expected a section such as '(:" + std::string(kind == std::string("domain") ? "predicates" : "init") +
                                         " ...)' but found " + forms::describe(section));
    }
    definition.sections.push_back(&section);
  }
  return definition;
}

void read_requirements(const SExpr& section, Requirements& requirements) {
  for (std::size_t i = 1; i < section.size(); ++i) {
    const SExpr& flag = section[i];
    if (flag.is_list || flag.atom.empty() || flag.atom[0] != ':') {
      throw SyntaxError(flag.loc, "expected a requirement flag such as ':typing' but found " + forms::describe(flag));
    }
    const auto requirement = parse_requirement(flag.atom);
    if (!requirement) throw UnknownRequirement(flag.loc, "unknown requirement '" + flag.atom + "'");
    if (!requirements.has(*requirement)) requirements.declared.push_back(*requirement);
  }
}

void expect_first(const SExpr*& slot, const SExpr& section) {
  if (slot != nullptr) {
    throw SyntaxError(section.loc, "a second '" + section[0].atom + "' section (the first is at line " +
                                       std::to_string(slot->loc.line) + ")");
  }
  slot = &section;
}

}  // namespace dartplan::pddl
