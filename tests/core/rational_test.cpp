#include <gtest/gtest.h>

#include "dartplan/core/rational.hpp"

namespace dartplan {
namespace {

Rational decimal(const char* text) { return *Rational::parse_decimal(text); }

// The order is exact where doubles are not, across signs and denominators.
TEST(Rational, OrdersQuotientsExactly) {
  EXPECT_LT(Rational(1, 3), decimal("0.3334"));
  EXPECT_GT(Rational(1, 3), decimal("0.3333"));
  EXPECT_EQ(Rational(2, 6) <=> Rational(1, 3), std::strong_ordering::equal);
  EXPECT_LT(Rational(-1, 2), Rational(-1, 3));
  EXPECT_GT(Rational(1, -3), Rational(-1, 2));
  EXPECT_LT(decimal("24.999"), decimal("25"));
  EXPECT_EQ(decimal("25") - decimal("24.999"), decimal("0.001"));
  EXPECT_LT(Rational(0), decimal("0.001"));
  EXPECT_GT(Rational(0), decimal("-0.001"));
  // Past 64 bits in the cross products: 10^12 / 7 against 10^12 / 7 plus 10^-12.
  const Rational big = Rational(1000000000000LL, 7);
  const Rational bigger = big + Rational(1, 1000000000000LL);
  EXPECT_LT(big, bigger);
  EXPECT_GT(bigger, big);
  EXPECT_EQ(big <=> big, std::strong_ordering::equal);
}

}  // namespace
}  // namespace dartplan
