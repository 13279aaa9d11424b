#pragma once

#include <string>

#include "dartplan/ground/ground_task.hpp"
#include "dartplan/ground/grounder.hpp"
#include "dartplan/core/rational.hpp"

namespace dartplan::io {

// The ground task, readably: atoms with their relaxed layers, fluents, every action with its
// duration and its happenings' conditions and effects, timed literals, the goal.
std::string format_ground_task(const ground::GroundTask& task);

// What `dartplan ground --stats` prints: sizes, actions per schema, time and memory per phase.
std::string format_grounding_stats(const ground::GroundTask& task, const ground::GroundingStats& stats);

// "60", "0.25", or "63.636 (700/11)" when three decimals do not say it exactly.
std::string exact_text(const Rational& value);

}  // namespace dartplan::io
