#pragma once

// Greedy best-first search over the macro task, with duplicate detection: from a state to one
// meeting the goals, or nothing within the limits.

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "macro_task.hpp"
#include "relaxed_heuristic.hpp"

namespace dartplan::solve::search {

// Work shared by the searches it is handed to in turn (sequential_search.hpp): each generated
// state costs `per_state`.
struct WorkBudget {
  std::uint64_t left = UINT64_MAX;
  std::uint64_t per_state = 1;

  bool spend() {
    if (left < per_state) return false;
    left -= per_state;
    return true;
  }
};

struct GreedyLimits {
  std::chrono::steady_clock::time_point deadline;  // a cap; sets *cut_short when it strikes
  std::size_t max_states = 2'000'000;
  const std::atomic<bool>* interrupted = nullptr;
  WorkBudget* work = nullptr;  // none: only max_states
  bool* cut_short = nullptr;
};

enum class Guidance {
  kAdditive,  // h_add over every successor
  // FF's search: the relaxed plan's size as h, and a state's successors those by its helpful
  // actions where it has any; the others are generated once the open list runs dry, so the
  // search stays complete. Goal groups need it, where every other vehicle's moves leave
  // h_add unchanged; on routes, all goals at once with it give plans with detours (makespans
  // 1.5 to 2 times longer after rescheduling).
  kHelpfulActions,
  // The same, but never the others: quick to give up where helpful actions lead nowhere (a
  // vehicle's solo plan that needs another one moved first), and incomplete.
  kHelpfulActionsOnly,
};

std::optional<std::vector<MacroId>> greedy_search(const MacroTask& task, RelaxedHeuristic& heuristic, const State& initial,
                                                  const std::vector<ground::Conjunction>& goals, Guidance guidance,
                                                  const GreedyLimits& limits);

}  // namespace dartplan::solve::search
