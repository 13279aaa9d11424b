#include <gtest/gtest.h>

#include <vector>

#include "ground/tuple_table.hpp"

namespace dartplan::ground {
namespace {

// Ids are dense and in order of first interning; a tuple is found again through every growth
// of the table, and tuples that differ only in length or head are different tuples.
TEST(TupleTable, InternsTuplesOfAnyLengthThroughEveryGrowth) {
  TupleTable table;
  std::vector<std::vector<std::uint32_t>> args;
  for (std::uint32_t i = 0; i < 3000; ++i) args.push_back(std::vector<std::uint32_t>(1 + i % 4, i / 4));
  for (std::uint32_t i = 0; i < args.size(); ++i) EXPECT_EQ(table.intern(i % 7, args[i]), i);
  EXPECT_EQ(table.size(), args.size());
  for (std::uint32_t i = 0; i < args.size(); ++i) {
    EXPECT_EQ(table.intern(i % 7, args[i]), i);
    EXPECT_EQ(table.find(i % 7, args[i]), i);
    EXPECT_EQ(table.head(i), i % 7);
    const std::span<const std::uint32_t> stored = table.args(i);
    EXPECT_EQ(std::vector<std::uint32_t>(stored.begin(), stored.end()), args[i]);
  }
  EXPECT_EQ(table.size(), args.size());
  const std::vector<std::uint32_t> one{0};
  const std::vector<std::uint32_t> two{0, 0};
  EXPECT_EQ(table.find(0, one), 0U);            // tuple 0: head 0, (0)
  EXPECT_EQ(table.find(1, two), 1U);            // tuple 1: head 1, (0 0)
  EXPECT_EQ(table.find(1, one), std::nullopt);  // a shorter tuple of the same head
  EXPECT_EQ(table.find(2, two), std::nullopt);  // the same arguments, another head
  EXPECT_EQ(table.find(0, {}), std::nullopt);
  EXPECT_EQ(table.intern(0, {}), args.size());  // no arguments at all is a tuple too
  EXPECT_EQ(table.find(0, {}), args.size());
}

}  // namespace
}  // namespace dartplan::ground
