#pragma once

#include "dartplan/ground/ground_task.hpp"

namespace dartplan::ground {

// Appends a ground action and its happenings (`end` is ignored for an instantaneous action) to
// `task`, numbering them after those already there; returns the action's new id.
ActionId append_action(GroundTask& task, GroundAction action, Happening start, Happening end);

// For a task whose parts still hold the atom ids of `from` (its actions, goal, timed literals):
// takes over just the atoms they mention, numbered densely in `from`'s order, and the initial
// atoms among them (an initial atom nothing mentions is not state), then builds the indexes.
void finish_with_atoms_of(GroundTask& task, const GroundTask& from);

// Builds the task's usage indexes from its happenings: who reads, adds, deletes each atom (an
// action's invariant is read by its start and its end) and who reads and writes each fluent.
void index_task(GroundTask& task);

}  // namespace dartplan::ground
