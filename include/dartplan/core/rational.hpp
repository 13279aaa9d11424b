#pragma once

#include <boost/multiprecision/cpp_int.hpp>
#include <compare>
#include <optional>
#include <string>
#include <string_view>

namespace dartplan {

// An exact rational number. PDDL numbers are decimals and railway durations are quotients of
// them (distance / speed); comparing them exactly is what makes tolerance and epsilon checks
// decidable (25 - 24.999 is exactly 0.001, not a hair below or above it).
class Rational {
 public:
  Rational() = default;
  Rational(long long value) : value_(value) {}  // NOLINT(google-explicit-constructor): 0, 1, ...
  Rational(long long numerator, long long denominator);

  // Parses "12", "-0.25", "+3.", ".5" exactly; nullopt for anything else.
  static std::optional<Rational> parse_decimal(std::string_view text);

  Rational operator+(const Rational& o) const { return Rational(value_ + o.value_); }
  Rational operator-(const Rational& o) const { return Rational(value_ - o.value_); }
  Rational operator*(const Rational& o) const { return Rational(value_ * o.value_); }
  // Throws std::domain_error on division by zero.
  Rational operator/(const Rational& o) const;
  Rational operator-() const { return Rational(-value_); }

  bool operator==(const Rational& o) const { return value_ == o.value_; }
  std::strong_ordering operator<=>(const Rational& o) const;

  bool is_zero() const { return value_ == 0; }
  // Equal values hash equally (states holding values are hashed: the search's).
  std::size_t hash() const { return boost::multiprecision::hash_value(value_); }
  Rational abs() const { return value_ < 0 ? -*this : *this; }
  double to_double() const;
  // Decimal with `places` digits after the point, rounded half away from zero.
  std::string to_decimal(int places) const;
  // The nearest integers below and above, and the nearest (halves away from zero), if they fit.
  std::optional<long long> floor_int() const;
  std::optional<long long> ceil_int() const;
  std::optional<long long> round_int() const;
  std::string numerator() const;
  std::string denominator() const;

 private:
  explicit Rational(boost::multiprecision::cpp_rational value) : value_(std::move(value)) {}

  boost::multiprecision::cpp_rational value_;
};

}  // namespace dartplan
