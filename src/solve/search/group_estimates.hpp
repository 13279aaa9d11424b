#pragma once

// The two estimates a group's timed search asks for at every node — FF's relaxed plan with its
// helpful actions, and the relaxed time to the goal — remembered by the part of the state they
// read: the atoms some macro needs and the goal's. The search's states differ mostly elsewhere
// (the rest of the network as the timeline leaves it), and its tries from later starts revisit
// the same positions: on the paper suite's L1 instance p41, half of the calls of one try repeat
// a state so projected, two thirds over an order's tries. The answers are the heuristics' own.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "macro_task.hpp"
#include "relaxed_duration.hpp"
#include "relaxed_heuristic.hpp"

namespace dartplan::solve::search {

class GroupEstimates {
 public:
  GroupEstimates(const MacroTask& macros, const std::vector<ground::Literal>& goals);

  struct RelaxedPlan {
    std::uint64_t size = 0;          // FF's heuristic
    std::vector<MacroId> helpful;    // its macros at the first layer, in id order
  };
  // nullopt where the relaxation cannot reach the goal from `s`. Valid until the next call.
  const std::optional<RelaxedPlan>& relaxed_plan(const State& s);
  std::optional<std::int64_t> time_to_goal(const State& s);

  const std::vector<ground::Conjunction>& goal() const { return goal_; }

 private:
  using Key = std::vector<std::uint64_t>;
  Key key_of(const State& s) const;
  bool room_left() const { return remembered_words_ < kMostWords; }

  // Beyond this (in words of keys and helpful lists) nothing more is remembered: the whole goal
  // as one group has every action as a macro.
  static constexpr std::size_t kMostWords = std::size_t{8} << 20;  // 64 MB

  const MacroTask& macros_;
  const std::vector<ground::Conjunction> goal_;
  RelaxedHeuristic heuristic_;
  RelaxedDuration remaining_;
  std::vector<ground::AtomId> read_;  // the atoms the estimates read, in id order
  std::unordered_map<Key, std::optional<RelaxedPlan>, StateHash> plans_;
  std::unordered_map<Key, std::optional<std::int64_t>, StateHash> times_;
  std::optional<RelaxedPlan> scratch_;  // the answer when there is no room to remember it
  std::size_t remembered_words_ = 0;
};

}  // namespace dartplan::solve::search
