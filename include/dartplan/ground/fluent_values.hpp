#pragma once

// The values of a ground task's fluents in one state, and what conditions, updates and durations
// read from them, exactly as the validator computes them: the search and the scheduler step a
// plan's numeric state with it. How happenings touch fluents is in interference.hpp.

#include <cstdint>
#include <optional>
#include <vector>

#include "dartplan/core/rational.hpp"
#include "dartplan/ground/ground_task.hpp"

namespace dartplan::ground {

// By FluentId; nullopt where a fluent has no value (undefined in the initial state).
using FluentValues = std::vector<std::optional<Rational>>;

FluentValues initial_fluent_values(const GroundTask& task);

// nullopt where the expression reads an undefined fluent, divides by zero, or reads ?duration
// or total-time without them.
std::optional<Rational> evaluate(const GroundExpr& e, const FluentValues& values,
                                 const std::optional<Rational>& duration = std::nullopt);
// False where a side has no value, as the validator counts such a comparison.
bool holds(const std::vector<NumericCondition>& conditions, const FluentValues& values,
           const std::optional<Rational>& duration = std::nullopt);
// The updates of one happening, every amount read before any of them is written, then applied in
// order. False, with `values` unchanged, where an amount or an updated fluent has no value.
bool apply(const std::vector<NumericEffect>& effects, FluentValues& values, const std::optional<Rational>& duration);

// The duration, in time units, an action starting in `values` takes: the shortest that its
// static bounds (`static_lower`..`static_upper`, in units) and its constraints on the state
// allow, a fixed one rounded to the nearest unit as unit_durations rounds; nullopt if none does.
std::optional<std::int64_t> duration_in_state(const DurationBounds& bounds, std::int64_t static_lower,
                                              std::int64_t static_upper, const FluentValues& values);

}  // namespace dartplan::ground
