#include "dartplan/pddl/sexpr.hpp"

#include <string>
#include <vector>

#include "dartplan/pddl/errors.hpp"
#include "dartplan/pddl/lexer.hpp"

namespace dartplan::pddl {

namespace {

SExpr open_list(const SourceLoc& loc) {
  SExpr list;
  list.is_list = true;
  list.loc = loc;
  return list;
}

SExpr make_atom(std::string text, const SourceLoc& loc) {
  SExpr atom;
  atom.atom = std::move(text);
  atom.loc = loc;
  return atom;
}

std::string position(const SourceLoc& loc) {
  return std::to_string(loc.line) + ":" + std::to_string(loc.col);
}

}  // namespace

SExpr read_sexpr(const SourceFile& file, SExprVisitor* visitor) {
  Lexer lexer(file);
  Token token = lexer.next();
  if (token.kind == TokenKind::kEnd) throw UnexpectedEndOfFile(token.loc, "the file is empty");
  if (token.kind == TokenKind::kClose) throw UnbalancedParenthesis(token.loc, "unexpected ')'");
  if (token.kind == TokenKind::kAtom) {
    throw SyntaxError(token.loc, "expected '(define' but found '" + token.text + "'");
  }

  // An explicit stack of open lists, so deep nesting cannot overflow the call stack.
  std::vector<SExpr> open;
  open.push_back(open_list(token.loc));
  while (!open.empty()) {
    token = lexer.next();
    switch (token.kind) {
      case TokenKind::kOpen:
        if (open.size() >= kMaxNesting) {
          throw SyntaxError(token.loc, "parentheses nested deeper than " +
                                           std::to_string(kMaxNesting) + " levels");
        }
        open.push_back(open_list(token.loc));
        break;
      case TokenKind::kAtom: {
        SExpr atom = make_atom(std::move(token.text), token.loc);
        if (visitor != nullptr && open.size() == 2 && visitor->take_item(open[0], open[1], atom)) break;
        open.back().items.push_back(std::move(atom));
        break;
      }
      case TokenKind::kClose: {
        open.back().close_loc = token.loc;
        if (open.size() == 1) {
          SExpr root = std::move(open.back());
          const Token after = lexer.next();
          if (after.kind == TokenKind::kClose) {
            throw UnbalancedParenthesis(after.loc, "unexpected ')' after the end of the definition");
          }
          if (after.kind != TokenKind::kEnd) {
            throw SyntaxError(after.loc, "unexpected text after the end of the definition");
          }
          return root;
        }
        SExpr done = std::move(open.back());
        open.pop_back();
        if (visitor != nullptr && open.size() == 2 && visitor->take_item(open[0], open[1], done)) break;
        if (visitor != nullptr && open.size() == 1) visitor->section_done(open[0], done);
        open.back().items.push_back(std::move(done));
        break;
      }
      case TokenKind::kEnd:
        throw UnexpectedEndOfFile(token.loc, "unexpected end of file: '(' at " +
                                                 position(open.back().loc) + " is not closed");
    }
  }
  return {};  // unreachable: the loop returns or throws
}

}  // namespace dartplan::pddl
