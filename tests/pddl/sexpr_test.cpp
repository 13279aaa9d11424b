#include "dartplan/pddl/sexpr.hpp"

#include <gtest/gtest.h>

#include <string>

#include "dartplan/pddl/errors.hpp"

namespace dartplan::pddl {
namespace {

// The file stays alive with the tree, since locations point into it.
struct Read {
  std::shared_ptr<const SourceFile> file;
  SExpr root;
};

Read read(const std::string& text) {
  auto file = SourceFile::from_string("t.pddl", text);
  SExpr root = read_sexpr(*file);
  return {file, std::move(root)};
}

TEST(SExpr, ReadsNestedListsWithPositions) {
  const Read read_result = read("(define\n (domain d) ())");
  const SExpr& root = read_result.root;
  ASSERT_TRUE(root.is_list);
  ASSERT_EQ(root.size(), 3U);
  EXPECT_TRUE(root[0].is_atom("define"));
  EXPECT_TRUE(root[1].has_head("domain"));
  EXPECT_EQ(root[1].loc.line, 2U);
  EXPECT_EQ(root[1].loc.col, 2U);
  EXPECT_EQ(root[1].close_loc.col, 11U);
  EXPECT_TRUE(root[2].is_list);
  EXPECT_EQ(root[2].size(), 0U);
}

TEST(SExpr, UnclosedParenthesisIsUnexpectedEndOfFile) {
  try {
    read("(define (domain d)\n  (:predicates (p)");
    FAIL();
  } catch (const UnexpectedEndOfFile& error) {
    EXPECT_EQ(error.line(), 2U);
    EXPECT_EQ(error.col(), 19U);
    EXPECT_NE(error.message().find("'(' at 2:3 is not closed"), std::string::npos) << error.what();
  }
}

TEST(SExpr, StrayClosingParenthesis) {
  EXPECT_THROW(read(")"), UnbalancedParenthesis);
  try {
    read("(define (domain d)))");
    FAIL();
  } catch (const UnbalancedParenthesis& error) {
    EXPECT_EQ(error.col(), 20U);
  }
}

TEST(SExpr, EmptyFileAndTrailingText) {
  EXPECT_THROW(read("  ; only a comment\n"), UnexpectedEndOfFile);
  EXPECT_THROW(read("(define (domain d)) (more)"), SyntaxError);
  EXPECT_THROW(read("define"), SyntaxError);
}

TEST(SExpr, NestingTooDeepIsAnErrorNotACrash) {
  const std::string deep(100000, '(');
  EXPECT_THROW(read(deep), SyntaxError);
  const std::string ok = std::string(kMaxNesting - 1, '(') + std::string(kMaxNesting - 1, ')');
  EXPECT_NO_THROW(read(ok));
}

}  // namespace
}  // namespace dartplan::pddl
