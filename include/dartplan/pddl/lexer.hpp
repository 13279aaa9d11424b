#pragma once

#include <cstddef>
#include <string>

#include "dartplan/pddl/source.hpp"

namespace dartplan::pddl {

enum class TokenKind { kOpen, kClose, kAtom, kEnd };

struct Token {
  TokenKind kind = TokenKind::kEnd;
  std::string text;  // atoms only, lower-cased: PDDL names are case-insensitive
  SourceLoc loc;
};

// Splits PDDL text into parentheses and atoms, skipping white space and `;` comments.
// An atom is a maximal run of name characters; which atoms are names, variables, keywords or
// numbers is decided by the parser. Any other character is a SyntaxError at its position.
class Lexer {
 public:
  explicit Lexer(const SourceFile& file);

  Token next();

 private:
  void skip_blanks_and_comments();
  SourceLoc here() const { return SourceLoc{file_, line_, col_}; }
  void advance();

  const SourceFile* file_;
  std::size_t pos_ = 0;
  std::uint32_t line_ = 1;
  std::uint32_t col_ = 1;
};

}  // namespace dartplan::pddl
