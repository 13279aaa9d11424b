#include "dartplan/core/time_units.hpp"

namespace dartplan {

std::optional<std::int64_t> to_units(const Rational& seconds, Rounding rounding) {
  const Rational scaled = seconds * Rational(kUnitsPerSecond);
  std::optional<long long> v;
  switch (rounding) {
    case Rounding::kNearest: v = scaled.round_int(); break;
    case Rounding::kUp: v = scaled.ceil_int(); break;
    case Rounding::kDown: v = scaled.floor_int(); break;
  }
  if (!v) return std::nullopt;
  return static_cast<std::int64_t>(*v);
}

bool on_unit_grid(const Rational& seconds) {
  const std::optional<std::int64_t> down = to_units(seconds, Rounding::kDown);
  return down && down == to_units(seconds, Rounding::kUp);
}

std::string units_text(std::int64_t units) {
  const bool negative = units < 0;
  const std::int64_t magnitude = negative ? -units : units;
  std::string fraction = std::to_string(magnitude % kUnitsPerSecond);
  fraction.insert(0, 3 - fraction.size(), '0');
  return (negative ? "-" : "") + std::to_string(magnitude / kUnitsPerSecond) + "." + fraction;
}

}  // namespace dartplan
