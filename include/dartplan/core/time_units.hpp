#pragma once

// Plans are timed in integer units of the printing resolution, 0.001: a plan the solver finds is
// exactly the plan that is printed, and every ε-separation survives printing.

#include <cstdint>
#include <optional>
#include <string>

#include "dartplan/core/rational.hpp"

namespace dartplan {

inline constexpr std::int64_t kUnitsPerSecond = 1000;

enum class Rounding { kNearest, kUp, kDown };

// `seconds` in units, rounded as asked; nullopt if that does not fit in 64 bits.
std::optional<std::int64_t> to_units(const Rational& seconds, Rounding rounding);

// Whether `seconds` is a whole number of units (a time a plan's happenings can be at).
bool on_unit_grid(const Rational& seconds);

// "12.345"
std::string units_text(std::int64_t units);

}  // namespace dartplan
