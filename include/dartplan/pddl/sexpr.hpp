#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "dartplan/pddl/source.hpp"

namespace dartplan::pddl {

// A parenthesised PDDL form: an atom or a list of forms, with where it stands in the file.
struct SExpr {
  bool is_list = false;
  std::string atom;            // lower-cased text, for atoms
  std::vector<SExpr> items;    // for lists
  SourceLoc loc;               // the atom, or the list's '('
  SourceLoc close_loc;         // the list's ')'

  bool is_atom() const { return !is_list; }
  bool is_atom(const char* text) const { return !is_list && atom == text; }
  std::size_t size() const { return items.size(); }
  const SExpr& operator[](std::size_t i) const { return items[i]; }
  // True if this is a list whose first item is the atom `head`.
  bool has_head(const char* head) const {
    return is_list && !items.empty() && items.front().is_atom(head);
  }
};

// Nesting deeper than this is rejected: no real PDDL file comes close, and it keeps the
// recursive parser within its stack.
inline constexpr std::size_t kMaxNesting = 512;

// Lets a reader act on a definition while it is read, so that its largest section (a problem's
// ':init' of a million facts) never exists as one tree: `section_done` sees each section (a
// list directly inside the top-level form) when it closes, and `take_item` each complete item
// of a section, which it may consume (return true: the item is not kept in the tree). Sections
// and items are passed in file order; the top-level form so far is given to both.
class SExprVisitor {
 public:
  virtual ~SExprVisitor() = default;
  virtual void section_done(const SExpr& /*top*/, const SExpr& /*section*/) {}
  virtual bool take_item(const SExpr& /*top*/, const SExpr& /*section*/, SExpr& /*item*/) { return false; }
};

// Reads the single top-level form of a file. Throws UnbalancedParenthesis for a ')' with no
// '(', UnexpectedEndOfFile for a '(' never closed, SyntaxError for text after the form.
SExpr read_sexpr(const SourceFile& file, SExprVisitor* visitor = nullptr);

}  // namespace dartplan::pddl
