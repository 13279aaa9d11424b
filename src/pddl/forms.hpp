#pragma once

// Small checks on s-expressions shared by the domain, problem and formula parsers.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "dartplan/pddl/sexpr.hpp"

namespace dartplan::pddl::forms {

bool is_number(std::string_view text);
bool is_variable(std::string_view text);  // ?name
bool is_keyword(std::string_view text);   // :name
bool is_name(std::string_view text);      // a letter, then letters, digits, '-' and '_'

// How a form is shown in a message: 'word', or '(head ...)' for a list.
std::string describe(const SExpr& form);

// Throw SyntaxError "expected <what>" unless the form has that shape.
const SExpr& expect_list(const SExpr& form, const char* what);
const std::string& expect_name(const SExpr& form, const char* what);
const std::string& expect_variable(const SExpr& form, const char* what);
double expect_number(const SExpr& form, const char* what);

// Throws unless `list` has exactly `count` items (including its head).
void expect_size(const SExpr& list, std::size_t count, const char* what);

// One entry of a typed list `a b - t c - (either u v) d`: the item, and the form naming its
// type (nullptr when none is given, meaning `object`).
struct TypedItem {
  const SExpr* item;
  const SExpr* type;
};

// Splits list.items[first..] into typed items. Throws on a '-' with no type after it.
std::vector<TypedItem> split_typed_list(const SExpr& list, std::size_t first);

}  // namespace dartplan::pddl::forms
