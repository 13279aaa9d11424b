#include <gtest/gtest.h>

#include "dartplan/core/rational.hpp"
#include "dartplan/core/time_units.hpp"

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

// Rounding to integers and to time units: exact, halves away from zero, and nothing where the
// answer does not fit in 64 bits.
TEST(Rational, RoundsExactly) {
  const Rational third = Rational(1, 3);
  EXPECT_EQ(to_units(third, Rounding::kDown), 333);
  EXPECT_EQ(to_units(third, Rounding::kUp), 334);
  EXPECT_EQ(to_units(third, Rounding::kNearest), 333);
  EXPECT_EQ(to_units(-third, Rounding::kDown), -334);
  EXPECT_EQ(to_units(-third, Rounding::kUp), -333);
  EXPECT_EQ(to_units(decimal("0.0005"), Rounding::kNearest), 1);
  EXPECT_EQ(to_units(decimal("-0.0005"), Rounding::kNearest), -1);
  EXPECT_EQ(to_units(Rational(700, 11), Rounding::kNearest), 63636);  // the six-point example's 70 / 1.1
  EXPECT_EQ(decimal("2.5").floor_int(), 2);
  EXPECT_EQ(decimal("-2.5").ceil_int(), -2);
  EXPECT_EQ(decimal("-2.5").round_int(), -3);
  const Rational large = Rational(1000000000000000LL) + third;
  EXPECT_EQ(to_units(large, Rounding::kUp), 1000000000000000334LL);
  EXPECT_EQ(to_units(large * Rational(1000), Rounding::kNearest), std::nullopt);
}

}  // namespace
}  // namespace dartplan
