#pragma once

// Where large-neighbourhood search looks: a plan's steps grouped by the objects of the goal's
// groups (a train's drives and boardings; a shared step — a turnout — to the group whose step
// first reads what it writes, before anything overwrites it), and neighbourhoods of a few such
// groups around the one that finishes last, chosen among those that touch what it touches. By
// objects in action arguments only, never by railway names.

#include <cstdint>
#include <optional>
#include <random>
#include <set>
#include <vector>

#include "dartplan/ground/ground_task.hpp"
#include "../search/goal_groups.hpp"
#include "dartplan/solve/timed_plan.hpp"

namespace dartplan::solve {

class Neighbourhoods {
 public:
  // Needs a goal of one conjunction with literals about at least two objects; groups() is
  // empty otherwise.
  explicit Neighbourhoods(const ground::GroundTask& task);

  std::size_t groups() const { return objects_.size(); }
  const std::vector<pddl::ObjectId>& objects() const { return objects_; }
  // The goal's groups (search/goal_groups.hpp): those of objects(), in its order, then the one
  // of the goal atoms without arguments, if any (no neighbourhood frees it).
  const std::vector<search::ObjectGroup>& goal_groups() const { return goal_groups_; }

  // The group (index into objects()) of each step of the plan; nullopt for a shared step whose
  // adds no group reads before they are overwritten, directly or through the shared steps that
  // read them.
  std::vector<std::optional<std::size_t>> owners(const TimedPlan& plan) const;
  // The groups that held up the group's last step (index into objects()), nearest first:
  // walking back from that step's start to the latest happening before it that interferes
  // with it (what it waited for: its own previous step, a turnout thrown, another train leaving
  // the track it needs), then from that step's start, and so on; each owner met once, the group
  // itself left out. `owner` is owners(plan).
  std::vector<std::size_t> holding_up(const TimedPlan& plan, const std::vector<std::optional<std::size_t>>& owner,
                                      std::size_t group) const;
  // `size` groups: one that finishes last, and others drawn, half the time, among those that
  // held it up, else among those whose steps touch atoms its steps touch (any group if too few
  // do).
  std::set<std::size_t> choose(const TimedPlan& plan, std::size_t size, std::mt19937_64& random) const;
  // Whether the group may use the action: its arguments name the group's object, or no group's.
  bool usable(ground::ActionId action, const std::set<std::size_t>& neighbourhood) const;

 private:
  std::optional<std::size_t> group_of(ground::ActionId action) const;

  const ground::GroundTask& task_;
  std::vector<pddl::ObjectId> objects_;
  std::vector<search::ObjectGroup> goal_groups_;
  std::vector<std::optional<std::size_t>> group_of_object_;  // by object index
};

}  // namespace dartplan::solve
