#pragma once

// The plan a model describes: the encoding's scheduled happenings paired into actions (each end
// with the start of its open execution), sorted as printed. A model that does not pair up (an
// end without a start, a start never ended) is a bug in an encoding: std::logic_error naming
// the happening and its time.

#include <z3++.h>

#include "dartplan/encodings/encoding.hpp"
#include "dartplan/ground/ground_task.hpp"
#include "dartplan/solve/timed_plan.hpp"

namespace dartplan::solve {

TimedPlan extract_plan(const ground::GroundTask& task, const z3::model& model, const encodings::Encoding& encoding);

}  // namespace dartplan::solve
