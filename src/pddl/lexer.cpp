#include "dartplan/pddl/lexer.hpp"

#include <cctype>
#include <string>

#include "dartplan/pddl/errors.hpp"

namespace dartplan::pddl {

namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

// Letters, digits and the punctuation PDDL names, variables, keywords, numbers and operators use.
bool is_atom_char(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (std::isalnum(u) != 0) return true;
  switch (c) {
    case '-': case '_': case '?': case ':': case '.': case '#': case '+': case '*': case '/':
    case '<': case '>': case '=': case '!': case '@': case '$': case '%': case '^': case '&':
    case '~': case '\'': case '[': case ']':
      return true;
    default:
      return false;
  }
}

std::string describe_char(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (std::isprint(u) != 0) return std::string("'") + c + "'";
  static constexpr char kHex[] = "0123456789abcdef";
  return std::string("byte 0x") + kHex[u >> 4U] + kHex[u & 0xFU];
}

}  // namespace

Lexer::Lexer(const SourceFile& file) : file_(&file) {
  // A UTF-8 byte-order mark is not part of the text.
  if (file.text.compare(0, 3, "\xEF\xBB\xBF") == 0) pos_ = 3;
}

void Lexer::advance() {
  if (file_->text[pos_] == '\n') {
    ++line_;
    col_ = 1;
  } else {
    ++col_;
  }
  ++pos_;
}

void Lexer::skip_blanks_and_comments() {
  const std::string& text = file_->text;
  while (pos_ < text.size()) {
    if (is_blank(text[pos_])) {
      advance();
    } else if (text[pos_] == ';') {
      while (pos_ < text.size() && text[pos_] != '\n') advance();
    } else {
      return;
    }
  }
}

Token Lexer::next() {
  skip_blanks_and_comments();
  const std::string& text = file_->text;
  Token token;
  token.loc = here();
  if (pos_ >= text.size()) {
    token.kind = TokenKind::kEnd;
    return token;
  }
  const char c = text[pos_];
  if (c == '(' || c == ')') {
    token.kind = c == '(' ? TokenKind::kOpen : TokenKind::kClose;
    advance();
    return token;
  }
  if (!is_atom_char(c)) {
    throw SyntaxError(token.loc, "unexpected character " + describe_char(c));
  }
  token.kind = TokenKind::kAtom;
  const std::size_t start = pos_;
  while (pos_ < text.size() && is_atom_char(text[pos_])) advance();
  token.text.reserve(pos_ - start);
  for (std::size_t i = start; i < pos_; ++i) {
    token.text.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(text[i]))));
  }
  return token;
}

}  // namespace dartplan::pddl
