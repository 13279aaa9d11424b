#include "forms.hpp"

#include <cstdlib>
#include <string>

#include "dartplan/pddl/errors.hpp"

namespace dartplan::pddl::forms {

namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }

// What the form is, for "expected X but found Y" messages.
std::string found(const SExpr& form) {
  if (form.is_list) return "a list " + describe(form);
  return "'" + form.atom + "'";
}

}  // namespace

bool is_number(std::string_view text) {
  std::size_t i = 0;
  if (i < text.size() && (text[i] == '-' || text[i] == '+')) ++i;
  bool digits = false;
  while (i < text.size() && is_digit(text[i])) { ++i; digits = true; }
  if (i < text.size() && text[i] == '.') {
    ++i;
    while (i < text.size() && is_digit(text[i])) { ++i; digits = true; }
  }
  return digits && i == text.size();
}

bool is_name(std::string_view text) {
  if (text.empty() || !is_letter(text[0])) return false;
  for (const char c : text) {
    if (!is_letter(c) && !is_digit(c) && c != '-' && c != '_') return false;
  }
  return true;
}

bool is_variable(std::string_view text) { return text.size() > 1 && text[0] == '?' && is_name(text.substr(1)); }
bool is_keyword(std::string_view text) { return text.size() > 1 && text[0] == ':' && is_name(text.substr(1)); }

std::string describe(const SExpr& form) {
  if (!form.is_list) return "'" + form.atom + "'";
  if (form.items.empty()) return "'()'";
  if (form.items.front().is_list) return "'((...) ...)'";
  return "'(" + form.items.front().atom + (form.items.size() > 1 ? " ...)'" : ")'");
}

const SExpr& expect_list(const SExpr& form, const char* what) {
  if (!form.is_list) throw SyntaxError(form.loc, std::string("expected ") + what + " but found " + found(form));
  return form;
}

const std::string& expect_name(const SExpr& form, const char* what) {
  if (form.is_list || !is_name(form.atom)) {
    throw SyntaxError(form.loc, std::string("expected ") + what + " but found " + found(form));
  }
  return form.atom;
}

const std::string& expect_variable(const SExpr& form, const char* what) {
  if (form.is_list || !is_variable(form.atom)) {
    throw SyntaxError(form.loc, std::string("expected ") + what + " but found " + found(form));
  }
  return form.atom;
}

double expect_number(const SExpr& form, const char* what) {
  if (form.is_list || !is_number(form.atom)) {
    throw SyntaxError(form.loc, std::string("expected ") + what + " but found " + found(form));
  }
  return std::strtod(form.atom.c_str(), nullptr);
}

void expect_size(const SExpr& list, std::size_t count, const char* what) {
  if (list.items.size() == count) return;
  if (list.items.size() > count) {
    throw SyntaxError(list.items[count].loc, std::string("unexpected ") + found(list.items[count]) +
                                                 ": " + what + " takes " + std::to_string(count - 1) +
                                                 (count == 2 ? " argument" : " arguments"));
  }
  throw SyntaxError(list.close_loc, std::string("missing argument: ") + what + " takes " +
                                        std::to_string(count - 1) +
                                        (count == 2 ? " argument" : " arguments"));
}

std::vector<TypedItem> split_typed_list(const SExpr& list, std::size_t first) {
  std::vector<TypedItem> result;
  std::size_t untyped_from = result.size();
  for (std::size_t i = first; i < list.items.size(); ++i) {
    const SExpr& item = list.items[i];
    if (item.is_atom("-")) {
      if (i + 1 >= list.items.size()) throw SyntaxError(item.loc, "expected a type after '-'");
      if (untyped_from == result.size()) throw SyntaxError(item.loc, "'-' with nothing before it to type");
      const SExpr* type = &list.items[++i];
      for (std::size_t k = untyped_from; k < result.size(); ++k) result[k].type = type;
      untyped_from = result.size();
      continue;
    }
    result.push_back(TypedItem{&item, nullptr});
  }
  return result;
}

}  // namespace dartplan::pddl::forms
