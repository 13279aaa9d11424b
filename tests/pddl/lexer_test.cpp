#include "dartplan/pddl/lexer.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "dartplan/pddl/errors.hpp"

namespace dartplan::pddl {
namespace {

std::vector<Token> lex_all(const std::string& text) {
  const auto file = SourceFile::from_string("t.pddl", text);
  Lexer lexer(*file);
  std::vector<Token> tokens;
  for (Token t = lexer.next(); t.kind != TokenKind::kEnd; t = lexer.next()) tokens.push_back(t);
  return tokens;
}

TEST(Lexer, SplitsParenthesesAtomsAndLowerCasesNames) {
  const auto tokens = lex_all("(Define (DOMAIN Rail-Way)\n  ?X :Typing 1.5 -2 #t <=)");
  ASSERT_EQ(tokens.size(), 13U);
  EXPECT_EQ(tokens[0].kind, TokenKind::kOpen);
  EXPECT_EQ(tokens[1].text, "define");
  EXPECT_EQ(tokens[4].text, "rail-way");
  EXPECT_EQ(tokens[6].text, "?x");
  EXPECT_EQ(tokens[7].text, ":typing");
  EXPECT_EQ(tokens[8].text, "1.5");
  EXPECT_EQ(tokens[9].text, "-2");
  EXPECT_EQ(tokens[10].text, "#t");
  EXPECT_EQ(tokens[11].text, "<=");
  EXPECT_EQ(tokens[12].kind, TokenKind::kClose);
}

TEST(Lexer, TracksLinesAndColumnsAcrossCommentsAndTabs) {
  const auto tokens = lex_all("; a comment (with parens)\n\t(p ; trailing\n   q)");
  ASSERT_EQ(tokens.size(), 4U);
  EXPECT_EQ(tokens[0].loc.line, 2U);
  EXPECT_EQ(tokens[0].loc.col, 2U);
  EXPECT_EQ(tokens[2].text, "q");
  EXPECT_EQ(tokens[2].loc.line, 3U);
  EXPECT_EQ(tokens[2].loc.col, 4U);
}

TEST(Lexer, WindowsLineEndingsAndByteOrderMark) {
  const auto tokens = lex_all("\xEF\xBB\xBF(a\r\nb)");
  ASSERT_EQ(tokens.size(), 4U);
  EXPECT_EQ(tokens[1].loc.col, 2U);
  EXPECT_EQ(tokens[2].text, "b");
  EXPECT_EQ(tokens[2].loc.line, 2U);
  EXPECT_EQ(tokens[2].loc.col, 1U);
}

TEST(Lexer, RejectsCharactersOutsidePddl) {
  try {
    lex_all("(p \"quoted\")");
    FAIL() << "expected a SyntaxError";
  } catch (const SyntaxError& error) {
    EXPECT_EQ(error.line(), 1U);
    EXPECT_EQ(error.col(), 4U);
    EXPECT_NE(error.message().find("unexpected character '\"'"), std::string::npos);
  }
  EXPECT_THROW(lex_all("(p \x01)"), SyntaxError);
  EXPECT_THROW(lex_all("(p \xC3\xA9)"), SyntaxError);
}

}  // namespace
}  // namespace dartplan::pddl
