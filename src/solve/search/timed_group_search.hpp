#pragma once

// One goal group's plan woven into a timeline of fixed happenings (the groups planned before):
// greedy best-first search over sequences of the group's own actions, each placed at the
// earliest time at which it fits — its conditions hold there, nothing it writes breaks what a
// placed happening needs, it is ε away from every happening it interferes with — so a train
// may wait on a siding for an opposing one to pass, as safe-interval planning does. Writing an
// atom that a placed happening needs otherwise later is allowed if the group writes it back in
// time (a train may stop on a track another one uses later, if it leaves before): an
// obligation with a deadline, carried by the search node.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "group_estimates.hpp"
#include "macro_task.hpp"
#include "timeline.hpp"

namespace dartplan::solve::search {

struct PlacedAction {
  ground::ActionId action;
  std::int64_t start;
};

struct TimedGroupLimits {
  std::chrono::steady_clock::time_point deadline;  // a cap; sets *cut_short when it strikes
  std::size_t max_expansions = 20'000;
  const std::atomic<bool>* interrupted = nullptr;
  bool* cut_short = nullptr;
  bool helpful_only = false;  // no second round with every successor
  std::size_t* expanded = nullptr;  // if given, counts the expansions made
  // Set when another try's answer made this one's unneeded: it stops as at an interrupt.
  const std::atomic<bool>* abandoned = nullptr;
};

// Whether the limits' clock struck or their flags stop the search (setting *cut_short when the
// clock did).
bool out_of_limits(const TimedGroupLimits& limits);

// The group's actions with their start times, in order; nullopt if none found within the
// limits. `macros` holds the actions the group may use, `estimates` are over them and the
// group's goal; no action starts before `not_before`.
// Nodes go by the time their path ends plus the relaxed time still needed, then by FF's count.
// The timeline's debts (what it needs and lacks, timeline.hpp) that the group can pay are its
// obligations from the start: it must pay them, too.
std::optional<std::vector<PlacedAction>> plan_group(const Timeline& timeline, const MacroTask& macros,
                                                    GroupEstimates& estimates, std::int64_t not_before,
                                                    const std::function<bool(ground::ActionId)>& shared,
                                                    const TimedGroupLimits& limits);

}  // namespace dartplan::solve::search
