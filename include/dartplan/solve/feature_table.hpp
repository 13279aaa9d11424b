#pragma once

// What each part of the planner takes, as a Markdown table made from the parts' own
// declarations: a row per construct of task_features.hpp (after one for what the grounder
// compiles away for all), a column per registered encoding and one for the searches that give
// first plans. `dartplan features` prints it; the README shows it, and a test holds the two equal.

#include <string>

#include "dartplan/ground/task_features.hpp"

namespace dartplan::solve {

std::string feature_table_markdown();

// The parts that take the feature, as the table's columns name them: "causal, parallel,
// sequential, search (partly)"; "none" if no part does.
std::string parts_taking(ground::TaskFeature feature);

}  // namespace dartplan::solve
