#pragma once

#include "dartplan/ground/ground_task.hpp"

namespace dartplan::ground {

// Builds the task's usage indexes from its happenings: who reads, adds, deletes each atom (an
// action's invariant is read by its start and its end) and who reads and writes each fluent.
void index_task(GroundTask& task);

}  // namespace dartplan::ground
