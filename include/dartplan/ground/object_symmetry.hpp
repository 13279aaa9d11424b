#pragma once

// Interchangeable objects: classes of objects any permutation of which maps the ground task to
// itself (initial state, goal, timed literals, and every action onto an action with the same
// conditions, effects and durations, renamed). Renaming such objects in a plan gives a plan
// with the same makespan, so a solver may look only at plans that use the objects of a class
// in order of first use (three matches in match-cellar: 3! equivalent plans become one).
//
// Found per pair: two objects of the same declared types whose transposition is an
// automorphism join the same class (transpositions with a common member generate every
// permutation of the class). Only propositional tasks without conditional effects are
// looked at; domain constants are never moved (the schemas name them).

#include <cstdint>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "dartplan/ground/ground_task.hpp"

namespace dartplan::ground {

class ObjectSymmetry {
 public:
  // At most `max_pair_checks` transpositions are tried (each costs what the two objects touch).
  explicit ObjectSymmetry(const GroundTask& task, std::size_t max_pair_checks = 20000);

  // Classes of at least two objects, each in ascending id order.
  const std::vector<std::vector<pddl::ObjectId>>& classes() const { return classes_; }

  // The renaming that, applied to a plan of (action, start) pairs, puts the objects of each
  // class in order of first use (the earliest start of an action naming it; unused ones last):
  // renaming[o] is o's new name. Identity outside the classes.
  std::vector<pddl::ObjectId> first_use_order(const std::vector<std::pair<ActionId, std::int64_t>>& plan) const;
  // The action with every argument renamed; nullopt if the task has none (not for a renaming
  // within the classes).
  std::optional<ActionId> image(ActionId action, const std::vector<pddl::ObjectId>& renaming) const;

 private:
  bool transposition_maps_task(pddl::ObjectId a, pddl::ObjectId b) const;
  std::optional<AtomId> image_atom(AtomId atom, pddl::ObjectId a, pddl::ObjectId b) const;
  bool same_renamed(const Conjunction& x, const Conjunction& y, pddl::ObjectId a, pddl::ObjectId b) const;
  bool same_renamed(const EffectList& x, const EffectList& y, pddl::ObjectId a, pddl::ObjectId b) const;
  std::optional<std::vector<Literal>> renamed(const std::vector<Literal>& literals, pddl::ObjectId a,
                                              pddl::ObjectId b) const;

  const GroundTask& task_;
  std::map<std::pair<pddl::PredicateId, std::vector<pddl::ObjectId>>, AtomId> atom_index_;
  std::map<std::tuple<std::uint32_t, std::uint32_t, std::vector<pddl::ObjectId>>, ActionId> action_index_;
  std::vector<std::vector<ActionId>> actions_of_;  // by object
  std::vector<std::vector<AtomId>> atoms_of_;      // by object
  std::vector<bool> initial_;                      // by atom
  std::vector<std::vector<pddl::ObjectId>> classes_;
  // Sorted once: the goal's disjuncts and the timed literals, compared with each pair's image.
  std::vector<std::vector<Literal>> goal_;
  std::vector<std::pair<Rational, Literal>> timed_;
};

}  // namespace dartplan::ground
