#include "dartplan/core/rational.hpp"

#include <limits>
#include <stdexcept>

namespace dartplan {

using boost::multiprecision::cpp_int;
using boost::multiprecision::cpp_rational;

Rational::Rational(long long numerator, long long denominator) {
  if (denominator == 0) throw std::domain_error("rational with denominator zero");
  // A quotient, not boost's (numerator, denominator) constructor: that one throws on a negative
  // denominator ("non-zero singular denominator").
  value_ = cpp_rational(numerator) / cpp_rational(denominator);
}

std::optional<Rational> Rational::parse_decimal(std::string_view text) {
  std::size_t i = 0;
  bool negative = false;
  if (i < text.size() && (text[i] == '-' || text[i] == '+')) negative = text[i++] == '-';
  cpp_int digits = 0;
  cpp_int scale = 1;
  bool any = false;
  bool after_point = false;
  for (; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '.' && !after_point) {
      after_point = true;
      continue;
    }
    if (c < '0' || c > '9') return std::nullopt;
    digits = digits * 10 + (c - '0');
    if (after_point) scale *= 10;
    any = true;
  }
  if (!any) return std::nullopt;
  cpp_rational value(digits, scale);
  return Rational(negative ? cpp_rational(-value) : value);
}

Rational Rational::operator/(const Rational& o) const {
  if (o.value_ == 0) throw std::domain_error("division by zero");
  return Rational(value_ / o.value_);
}

std::strong_ordering Rational::operator<=>(const Rational& o) const {
  // Cross-multiplied (denominators are positive): boost's own comparison runs a loop of
  // divisions, and comparing durations was a tenth of grounding a VL3 railway instance.
  namespace mp = boost::multiprecision;
  const int c = (mp::numerator(value_) * mp::denominator(o.value_)).compare(mp::numerator(o.value_) * mp::denominator(value_));
  if (c < 0) return std::strong_ordering::less;
  if (c > 0) return std::strong_ordering::greater;
  return std::strong_ordering::equal;
}

double Rational::to_double() const { return value_.convert_to<double>(); }

std::string Rational::to_decimal(int places) const {
  cpp_int scale = 1;
  for (int i = 0; i < places; ++i) scale *= 10;
  const cpp_int num = boost::multiprecision::numerator(value_);
  const cpp_int den = boost::multiprecision::denominator(value_);
  const bool negative = num < 0;
  const cpp_int magnitude = negative ? cpp_int(-num) : num;
  // round(|x| * 10^places) half away from zero
  const cpp_int scaled = (magnitude * scale * 2 + den) / (den * 2);
  std::string digits = scaled.str();
  if (places > 0) {
    if (digits.size() <= static_cast<std::size_t>(places)) {
      digits.insert(0, static_cast<std::size_t>(places) - digits.size() + 1, '0');
    }
    digits.insert(digits.size() - static_cast<std::size_t>(places), ".");
  }
  return (negative && scaled != 0 ? "-" : "") + digits;
}

namespace {

std::optional<long long> fits(const cpp_int& value) {
  if (value > cpp_int(std::numeric_limits<long long>::max()) || value < cpp_int(std::numeric_limits<long long>::min())) {
    return std::nullopt;
  }
  return value.convert_to<long long>();
}

// Floor division for a positive denominator.
cpp_int floor_div(const cpp_int& num, const cpp_int& den) {
  cpp_int q = num / den;  // truncates toward zero
  if (num % den != 0 && num < 0) q -= 1;
  return q;
}

}  // namespace

std::optional<long long> Rational::floor_int() const {
  return fits(floor_div(boost::multiprecision::numerator(value_), boost::multiprecision::denominator(value_)));
}

std::optional<long long> Rational::ceil_int() const {
  return fits(-floor_div(-boost::multiprecision::numerator(value_), boost::multiprecision::denominator(value_)));
}

std::optional<long long> Rational::round_int() const {
  const cpp_int num = boost::multiprecision::numerator(value_);
  const cpp_int den = boost::multiprecision::denominator(value_);
  const cpp_int magnitude = num < 0 ? cpp_int(-num) : num;
  const cpp_int rounded = (magnitude * 2 + den) / (den * 2);
  return fits(num < 0 ? cpp_int(-rounded) : rounded);
}

std::string Rational::numerator() const { return boost::multiprecision::numerator(value_).str(); }
std::string Rational::denominator() const { return boost::multiprecision::denominator(value_).str(); }

}  // namespace dartplan
