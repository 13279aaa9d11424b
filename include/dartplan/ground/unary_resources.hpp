#pragma once

// Who writes each atom, and the unary resources that follows from it: atoms written as one (the
// same adders and deleters), where every deleter is the start of a durative action that needs
// one of them there and whose end, the only kind of adder, gives them all back. While such a
// holder runs, every holder's start condition is false, so holders run one at a time, an ε
// apart (a segment of single track both directions use; match-cellar's one free hand). The
// one-machine bound queues jobs on them; the causal encoding orders their holders.

#include <vector>

#include "dartplan/ground/ground_task.hpp"

namespace dartplan::ground {

// The happenings that add an atom and those that delete it, sorted. An atom a conditional
// effect or a timed literal writes is `irregular`: neither a resource nor a position.
struct AtomWriters {
  std::vector<HappeningId> adders;
  std::vector<HappeningId> deleters;
  bool irregular = false;
  bool operator<(const AtomWriters& o) const;
};
IdVector<AtomId, AtomWriters> atom_writers(const GroundTask& task);

struct UnaryResource {
  std::vector<AtomId> atoms;
  std::vector<ActionId> holders;  // sorted, each once
};
std::vector<UnaryResource> unary_resources(const GroundTask& task, const IdVector<AtomId, AtomWriters>& writers);

// Atoms that only hold while the action whose start gives them runs: false initially, every
// adder a start whose own end deletes them (a match's light, a turned doorknob). An action that
// needs one runs within such an action: the task requires concurrency.
std::vector<AtomId> atoms_held_only_while_running(const GroundTask& task);

}  // namespace dartplan::ground
