#pragma once

// A relaxation of a ground task to a few of its goal objects, for proofs that no plan exists.
//
// Any plan is also a sequence of snap actions (starts, ends, instantaneous actions): each reads
// its conditions in the state before it, every running action's invariant holds after each one,
// and the goal holds at the end with nothing running. Durations, numbers and the times between
// happenings are ignored, so if no such sequence of the relaxed task reaches its goal, the task
// has no plan.
//
// Dropping the objects of other goals (other trains) drops their atoms, goals and actions. That
// is a relaxation only where what the dropped actions give to the atoms left is accounted for:
// - an atom no kept action deletes is made true from the start;
// - a token (a segment's track-accessible): every taker needs it and takes it at its start, only
//   takers' ends give it back; the dropped taker's hold is forgotten, the atom stays true;
// - a place in a group of atoms of which at most one holds (a point's free, or a train at it):
//   every action adding a member needs and deletes another, every action deleting the place
//   needs it, and the dropped actions only move the group between the place and the members of
//   dropped objects; those members count as the place, so the point is free where a dropped
//   train stood.
// The atoms given this way must never be read negatively. Anything else a dropped action writes
// makes the projection inapplicable, with the reason.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "dartplan/ground/ground_task.hpp"
#include "dartplan/solve/projection_proof.hpp"

namespace dartplan::solve::proofs {

inline constexpr std::uint32_t kNotRunning = UINT32_MAX;

// Atoms by their index in ProjectedTask::atoms.
struct LocalConjunction {
  std::vector<std::uint32_t> need_true;
  std::vector<std::uint32_t> need_false;
};

struct SnapRule {
  ground::Happening::Kind kind = ground::Happening::Kind::kInstant;
  std::uint32_t durative = kNotRunning;  // index into ProjectedTask::durative for starts and ends
  LocalConjunction condition;            // an end's: its at-end conditions
  std::vector<std::uint32_t> adds;
  std::vector<std::uint32_t> deletes;
  ground::ActionId action;  // whose snap it is
};

// A group of atoms and running actions of which at most one holds in any state of the task
// (a running action counts once per instance).
struct ExclusiveGroup {
  std::vector<ground::AtomId> atoms;
  std::vector<ground::ActionId> running;
};

// A kept atom that also counts as true where a dropped member of its group holds (a point
// where a dropped train stands, a segment a dropped train's drive holds).
struct StandIn {
  std::uint32_t atom = 0;  // by index in ProjectedTask::atoms
  std::size_t group = 0;   // by index in ProjectedTask::groups
  std::vector<ground::AtomId> atoms;
  std::vector<ground::ActionId> running;
};

struct ProjectedTask {
  std::vector<ground::AtomId> atoms;           // the atoms kept
  std::vector<std::uint32_t> initial;          // true at the start
  std::vector<SnapRule> snaps;
  std::vector<ground::ActionId> durative;      // the durative actions kept
  std::vector<LocalConjunction> invariants;    // by durative index
  std::vector<std::uint32_t> end_of;           // by durative index: its end's index in snaps
  std::vector<LocalConjunction> goal;          // a disjunction

  // Why the relaxation is one, for a certificate: what the dropped actions' adds rest on.
  std::vector<std::uint32_t> never_deleted;    // atoms no kept action deletes: true throughout
  std::vector<ExclusiveGroup> groups;
  std::vector<StandIn> stand_ins;
  std::vector<std::pair<ground::AtomId, ground::AtomId>> always_equal;  // used by the tokens
};


class TaskFacts;

// Projections of one task: what they read of the whole task is worked out once.
class ObjectProjector {
 public:
  explicit ObjectProjector(const ground::GroundTask& task);
  ~ObjectProjector();
  ObjectProjector(const ObjectProjector&) = delete;
  ObjectProjector& operator=(const ObjectProjector&) = delete;

  // The task relaxed to `kept` with `dropped` (the other goal objects) set aside, or why it
  // cannot be (a string).
  std::variant<ProjectedTask, std::string> project(const std::vector<pddl::ObjectId>& kept,
                                                   const std::vector<pddl::ObjectId>& dropped, AtomScope scope) const;

 private:
  const ground::GroundTask& task_;
  std::unique_ptr<TaskFacts> facts_;
};

}  // namespace dartplan::solve::proofs
