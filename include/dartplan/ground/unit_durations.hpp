#pragma once

// Durations in time units (core/time_units.hpp), as every encoding, the search and the bounds
// use them.

#include <cstdint>

#include "dartplan/core/strong_id.hpp"
#include "dartplan/ground/ground_task.hpp"

namespace dartplan::ground {

inline constexpr std::int64_t kUnboundedUnits = INT64_MAX / 4;

// The duration of a ground action in units: a fixed one rounded to the nearest unit (the printed
// duration is then within half a unit of the true one, well inside the validator's tolerance),
// bounds rounded inwards. Empty bounds (nothing printable fits) make the action unusable.
// Instantaneous actions get 1..1, which nothing reads.
struct UnitDuration {
  std::int64_t lower = 1;
  std::int64_t upper = 1;
  bool usable = true;
  bool fixed() const { return lower == upper; }
};

IdVector<ActionId, UnitDuration> unit_durations(const GroundTask& task);

}  // namespace dartplan::ground
