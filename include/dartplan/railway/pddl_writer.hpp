#pragma once

#include <string>

#include "dartplan/railway/instance.hpp"

namespace dartplan::railway {

// The instance as a PDDL problem for domains/railway/domain.pddl (the published vocabulary).
// Trains get train-not-blocked and engine-not-damaged facts for every point on track of their
// gauge, except where they are blocked or their engine failed, so that the faithful domain lets
// them depart from any point (its quirk; domain-fixed.pddl does not need them).
std::string write_problem(const Instance& instance);

// "3", "2.5", "0.125": a fixed-point quantity with `decimals` decimals, trailing zeros dropped.
std::string fixed_text(std::int64_t value, int decimals);

}  // namespace dartplan::railway
