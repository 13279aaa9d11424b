#include "dartplan/solve/sequential_search.hpp"

#include "../../encodings/common/touches.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <queue>
#include <tuple>
#include <unordered_map>
#include <utility>

namespace dartplan::solve {

using ground::GroundAction;
using ground::Literal;

namespace {

using State = std::vector<std::uint64_t>;  // one bit per atom

bool test(const State& s, std::uint32_t atom) { return ((s[atom / 64] >> (atom % 64)) & 1U) != 0; }
void set(State& s, std::uint32_t atom, bool value) {
  const std::uint64_t bit = std::uint64_t{1} << (atom % 64);
  s[atom / 64] = value ? (s[atom / 64] | bit) : (s[atom / 64] & ~bit);
}

struct StateHash {
  std::size_t operator()(const State& s) const {
    std::uint64_t h = 1469598103934665603ULL;
    for (const std::uint64_t w : s) h = (h ^ w) * 1099511628211ULL;
    return static_cast<std::size_t>(h);
  }
};

// One action run from start to end with nothing in between.
struct MacroAction {
  std::vector<Literal> before;  // read before the start
  std::vector<Literal> during;  // read after the start's effects (invariant and end condition)
  std::vector<std::uint32_t> start_adds, start_deletes, end_adds, end_deletes;
  std::vector<std::uint32_t> relaxed_needs;  // positive atoms it needs from before it starts
  std::vector<std::uint32_t> relaxed_adds;
};

bool holds(const State& s, const std::vector<Literal>& literals) {
  for (const Literal& l : literals) {
    if (test(s, l.atom.value) != l.positive) return false;
  }
  return true;
}

void apply(State& s, const std::vector<std::uint32_t>& deletes, const std::vector<std::uint32_t>& adds) {
  for (const std::uint32_t a : deletes) set(s, a, false);
  for (const std::uint32_t a : adds) set(s, a, true);
}

std::vector<std::uint32_t> ids(const std::vector<ground::AtomId>& atoms) {
  std::vector<std::uint32_t> out;
  for (const ground::AtomId a : atoms) out.push_back(a.value);
  return out;
}

bool searchable(const ground::GroundTask& task) {
  if (!task.timed_literals.empty() || !task.fluents.empty()) return false;
  for (const ground::Happening& h : task.happenings) {
    if (!h.conditional.empty() || !h.condition.numeric.empty() || !h.effects.numeric.empty()) return false;
  }
  for (const GroundAction& a : task.actions) {
    if (!a.invariant.numeric.empty()) return false;
  }
  for (const ground::Conjunction& g : task.goal) {
    if (!g.numeric.empty()) return false;
  }
  return true;
}

// The macros whose start conditions hold in a state, found through one positive condition
// atom each instead of testing every macro.
class Applicable {
 public:
  void index(const std::vector<std::pair<std::uint32_t, MacroAction>>& macros, std::size_t atoms) {
    by_atom_.assign(atoms, {});
    always_.clear();
    for (std::uint32_t m = 0; m < macros.size(); ++m) {
      const auto& before = macros[m].second.before;
      const auto key = std::find_if(before.begin(), before.end(), [](const Literal& l) { return l.positive; });
      if (key == before.end()) {
        always_.push_back(m);
      } else {
        by_atom_[key->atom.index()].push_back(m);
      }
    }
  }
  std::vector<std::uint32_t> of(const State& s, const std::vector<std::pair<std::uint32_t, MacroAction>>& macros) const {
    std::vector<std::uint32_t> out;
    auto consider = [&](std::uint32_t m) {
      if (holds(s, macros[m].second.before)) out.push_back(m);
    };
    for (const std::uint32_t m : always_) consider(m);
    for (std::size_t w = 0; w < s.size(); ++w) {
      for (std::uint64_t bits = s[w]; bits != 0; bits &= bits - 1) {
        const std::size_t atom = w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits));
        if (atom < by_atom_.size()) {
          for (const std::uint32_t m : by_atom_[atom]) consider(m);
        }
      }
    }
    std::sort(out.begin(), out.end());  // the same order as testing every macro
    return out;
  }

 private:
  std::vector<std::vector<std::uint32_t>> by_atom_;
  std::vector<std::uint32_t> always_;
};

// Goal literals about one object (the first argument of their atoms).
struct ObjectGroup {
  std::uint32_t object = UINT32_MAX;  // ObjectId value; UINT32_MAX for atoms without arguments
  std::vector<Literal> goals;
};

class Search {
 public:
  Search(const ground::GroundTask& task, const SequentialSearchLimits& limits) : task_(task), limits_(limits) {
    const std::vector<encodings::UnitDuration> durations = encodings::unit_durations(task);
    for (std::size_t i = 0; i < task.actions.size(); ++i) {
      const GroundAction& a = task.actions[i];
      if (!durations[i].usable) continue;
      MacroAction m;
      const ground::Happening& start = task.happening(a.start);
      m.before = start.condition.literals;
      m.start_adds = ids(start.effects.adds);
      m.start_deletes = ids(start.effects.deletes);
      if (a.durative) {
        const ground::Happening& end = task.happening(a.end);
        m.during = a.invariant.literals;
        m.during.insert(m.during.end(), end.condition.literals.begin(), end.condition.literals.end());
        m.end_adds = ids(end.effects.adds);
        m.end_deletes = ids(end.effects.deletes);
      }
      auto need = [&](const Literal& l, bool after_start) {
        if (!l.positive) return;
        if (after_start && std::find(m.start_adds.begin(), m.start_adds.end(), l.atom.value) != m.start_adds.end()) return;
        m.relaxed_needs.push_back(l.atom.value);
      };
      for (const Literal& l : m.before) need(l, false);
      for (const Literal& l : m.during) need(l, true);
      std::sort(m.relaxed_needs.begin(), m.relaxed_needs.end());
      m.relaxed_needs.erase(std::unique(m.relaxed_needs.begin(), m.relaxed_needs.end()), m.relaxed_needs.end());
      m.relaxed_adds = m.start_adds;
      m.relaxed_adds.insert(m.relaxed_adds.end(), m.end_adds.begin(), m.end_adds.end());
      macros_.emplace_back(static_cast<std::uint32_t>(i), std::move(m));
    }
    applicable_.index(macros_, task.atoms.size());
    needed_by_.resize(task.atoms.size());
    for (std::uint32_t m = 0; m < macros_.size(); ++m) {
      for (const std::uint32_t a : macros_[m].second.relaxed_needs) needed_by_[a].push_back(m);
    }
  }

  // Does executing these macros one after another from the initial state reach the goal?
  bool reaches_goal(const std::vector<std::uint32_t>& plan) const {
    State s = initial_state();
    for (const std::uint32_t m : plan) {
      const MacroAction& macro = macros_[m].second;
      if (!holds(s, macro.before)) return false;
      apply(s, macro.start_deletes, macro.start_adds);
      if (!holds(s, macro.during)) return false;
      apply(s, macro.end_deletes, macro.end_adds);
    }
    return is_goal(s);
  }

  // Drops, latest first, every action the plan reaches the goal without: what is left is
  // needed, each action establishing something a later one or the goal reads.
  std::vector<ground::ActionId> without_useless_actions(std::vector<std::uint32_t> plan) const {
    for (std::size_t i = plan.size(); i-- > 0;) {
      std::vector<std::uint32_t> shorter = plan;
      shorter.erase(shorter.begin() + static_cast<std::ptrdiff_t>(i));
      if (reaches_goal(shorter)) plan = std::move(shorter);
    }
    std::vector<ground::ActionId> out;
    for (const std::uint32_t m : plan) out.push_back(ground::ActionId{macros_[m].first});
    return out;
  }

  State initial_state() const {
    State initial((task_.atoms.size() + 63) / 64, 0);
    for (const ground::AtomId a : task_.initial_atoms) set(initial, a.value, true);
    return initial;
  }

  // All goals at once for half the time; then, where the goal is one conjunction, its atoms
  // grouped by their first argument (a train's, a package's goals) and reached group after
  // group, each search starting where the last ended with the earlier groups still required.
  // Routes need this: with every train's goals at once the search runs trains head-on into
  // each other and wanders; one train after another always gets through a network where each
  // has its own depot.
  std::optional<std::vector<ground::ActionId>> run() {
    const auto start = std::chrono::steady_clock::now();
    const auto deadline = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                      std::chrono::duration<double>(limits_.seconds));
    goals_ = task_.goal;
    const State initial = initial_state();
    if (auto plan = search(initial, start + (deadline - start) / 2, false)) return without_useless_actions(*plan);
    if (task_.goal.size() != 1) return std::nullopt;
    std::vector<ObjectGroup> groups = goal_groups(task_.goal.front());
    if (groups.size() < 2) return std::nullopt;
    // Groups that get in each other's way least go one after another (trains heading the same
    // way follow each other, once rescheduled) — where each group's plan on its own moves only
    // its own object (vehicles with depots of their own). Where they stand in each other's way
    // from the start (trains queued on one track), the goal's own order, which is usually the
    // order they stand in, is kept. The solo plans get at most half of the time left.
    const auto now = std::chrono::steady_clock::now();
    if (const auto solo = separable_solo_plans(groups, initial, now + (deadline - now) / 2)) {
      std::vector<ObjectGroup> reordered;
      for (const std::size_t g : least_interfering_order(*solo)) reordered.push_back(groups[g]);
      groups = std::move(reordered);
    }
    auto whole = group_after_group(groups, initial, deadline);
    goals_ = task_.goal;
    if (!whole || !reaches_goal(*whole)) return std::nullopt;
    return without_useless_actions(*whole);
  }

  // Reaches the groups' goals one group after another, each search from where the last ended
  // with the earlier groups still required.
  std::optional<std::vector<std::uint32_t>> group_after_group(const std::vector<ObjectGroup>& groups, State at,
                                                              std::chrono::steady_clock::time_point deadline) {
    std::vector<std::uint32_t> whole;
    ground::Conjunction required;
    for (const ObjectGroup& group : groups) {
      required.literals.insert(required.literals.end(), group.goals.begin(), group.goals.end());
      goals_ = {required};
      const auto part = search(at, deadline, true);
      if (!part) return std::nullopt;
      for (const std::uint32_t m : *part) {
        const MacroAction& macro = macros_[m].second;
        apply(at, macro.start_deletes, macro.start_adds);
        apply(at, macro.end_deletes, macro.end_adds);
      }
      whole.insert(whole.end(), part->begin(), part->end());
    }
    return whole;
  }

  // Each group's plan on its own from the initial state, if every one moves only its own
  // object: nullopt as soon as one has an action about (first argument) another group's
  // object, or is not found in time.
  std::optional<std::vector<std::vector<std::uint32_t>>> separable_solo_plans(
      const std::vector<ObjectGroup>& groups, const State& initial, std::chrono::steady_clock::time_point deadline) {
    std::unordered_map<std::uint32_t, std::size_t> group_of;
    for (std::size_t g = 0; g < groups.size(); ++g) group_of.emplace(groups[g].object, g);
    std::vector<std::vector<std::uint32_t>> out;
    for (std::size_t g = 0; g < groups.size(); ++g) {
      goals_ = {ground::Conjunction{groups[g].goals, {}}};
      auto plan = search(initial, deadline, true);
      if (!plan) return std::nullopt;
      for (const std::uint32_t m : *plan) {
        const GroundAction& action = task_.actions[macros_[m].first];
        if (action.args.empty()) continue;
        const auto other = group_of.find(action.args.front().value);
        if (other != group_of.end() && other->second != g) return std::nullopt;
      }
      out.push_back(std::move(*plan));
    }
    return out;
  }

  // Starting with the first group, next the one whose solo plan, scheduled after the last one's,
  // lengthens the pair's makespan least.
  std::vector<std::size_t> least_interfering_order(const std::vector<std::vector<std::uint32_t>>& solo) const {
    auto actions = [&](const std::vector<std::uint32_t>& plan) {
      std::vector<ground::ActionId> out;
      for (const std::uint32_t m : plan) out.push_back(ground::ActionId{macros_[m].first});
      return out;
    };
    std::vector<std::int64_t> alone;
    for (const auto& plan : solo) alone.push_back(earliest_schedule(task_, actions(plan), 1).makespan);
    auto extra = [&](std::size_t a, std::size_t b) {
      std::vector<ground::ActionId> both = actions(solo[a]);
      const std::vector<ground::ActionId> second = actions(solo[b]);
      both.insert(both.end(), second.begin(), second.end());
      return earliest_schedule(task_, both, 1).makespan - std::max(alone[a], alone[b]);
    };
    std::vector<std::size_t> order{0};
    std::vector<bool> placed(solo.size(), false);
    placed[0] = true;
    while (order.size() < solo.size()) {
      std::size_t best = SIZE_MAX;
      std::int64_t best_extra = INT64_MAX;
      for (std::size_t g = 0; g < solo.size(); ++g) {
        if (placed[g]) continue;
        const std::int64_t e = extra(order.back(), g);
        if (e < best_extra) {
          best_extra = e;
          best = g;
        }
      }
      placed[best] = true;
      order.push_back(best);
    }
    return order;
  }

 private:
  // The goal's literals by the first argument of their atom, in order of first appearance.
  std::vector<ObjectGroup> goal_groups(const ground::Conjunction& goal) const {
    std::vector<ObjectGroup> groups;
    std::unordered_map<std::uint32_t, std::size_t> group_of;
    for (const Literal& l : goal.literals) {
      const ground::GroundAtom& atom = task_.atom(l.atom);
      const std::uint32_t key = atom.args.empty() ? UINT32_MAX : atom.args.front().value;
      const auto [it, fresh] = group_of.emplace(key, groups.size());
      if (fresh) groups.push_back({key, {}});
      groups[it->second].goals.push_back(l);
    }
    return groups;
  }

  // Greedy best-first search on h_add; the macros from `initial` to a state meeting goals_, or
  // nullopt by the deadline. With `helpful_only` it is FF's search instead: the relaxed plan's
  // length as h, and a state's successors those by its helpful actions where it has any. The
  // goal groups' searches need that, where every other vehicle's moves leave h_add unchanged;
  // the first search does not use it: on routes it finds plans with detours (makespans 1.5 to 2
  // times longer after rescheduling).
  std::optional<std::vector<std::uint32_t>> search(const State& initial, std::chrono::steady_clock::time_point deadline,
                                                   bool helpful_only) {
    struct Node {
      std::uint32_t parent;
      std::uint32_t macro;
    };
    std::vector<State> states{initial};
    std::vector<Node> nodes{{UINT32_MAX, UINT32_MAX}};
    std::unordered_map<State, std::uint32_t, StateHash> seen{{initial, 0}};
    using Entry = std::tuple<std::uint64_t, std::uint32_t, std::uint32_t>;  // h, depth, node
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    const auto h0 = heuristic(initial);
    if (!h0) return std::nullopt;
    open.emplace(*h0, 0, 0);
    std::size_t expanded = 0;
    while (!open.empty()) {
      const auto [h, d, n] = open.top();
      open.pop();
      if (is_goal(states[n])) return path(nodes, n);
      if ((++expanded & 63U) == 0 && (std::chrono::steady_clock::now() > deadline ||
                                      (limits_.interrupted != nullptr && limits_.interrupted->load()))) {
        return std::nullopt;
      }
      std::vector<std::uint32_t> successors = applicable_.of(states[n], macros_);
      if (helpful_only) {
        (void)heuristic(states[n]);
        mark_relaxed_plan();
        std::vector<std::uint32_t> helpful;
        for (const std::uint32_t m : successors) {
          if (helpful_[m]) helpful.push_back(m);
        }
        if (!helpful.empty()) successors = std::move(helpful);
      }
      for (const std::uint32_t m : successors) {
        const MacroAction& macro = macros_[m].second;
        State next = states[n];
        apply(next, macro.start_deletes, macro.start_adds);
        if (!holds(next, macro.during)) continue;
        apply(next, macro.end_deletes, macro.end_adds);
        if (seen.count(next) != 0U) continue;
        auto hn = heuristic(next);
        if (!hn) continue;
        if (helpful_only) hn = mark_relaxed_plan();
        if (states.size() >= limits_.max_states) return std::nullopt;
        const auto id = static_cast<std::uint32_t>(states.size());
        seen.emplace(next, id);
        states.push_back(std::move(next));
        nodes.push_back({n, m});
        open.emplace(*hn, d + 1, id);
      }
    }
    return std::nullopt;
  }

  bool is_goal(const State& s) const {
    for (const ground::Conjunction& g : goals_) {
      if (holds(s, g.literals)) return true;
    }
    return false;
  }

  template <class Nodes>
  static std::vector<std::uint32_t> path(const Nodes& nodes, std::uint32_t n) {
    std::vector<std::uint32_t> out;
    for (; nodes[n].parent != UINT32_MAX; n = nodes[n].parent) out.push_back(nodes[n].macro);
    std::reverse(out.begin(), out.end());
    return out;
  }

  // h_add with unit costs: the sum of the relaxed costs of the goal's positive atoms (of its
  // cheapest disjunct); nullopt if the relaxation cannot reach the goal.
  std::optional<std::uint64_t> heuristic(const State& s) {
    constexpr std::uint64_t kInf = UINT64_MAX / 4;
    cost_.assign(task_.atoms.size(), kInf);
    supporter_.assign(task_.atoms.size(), UINT32_MAX);
    missing_.resize(macros_.size());
    accumulated_.assign(macros_.size(), 0);
    using Item = std::pair<std::uint64_t, std::uint32_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    for (std::uint32_t a = 0; a < task_.atoms.size(); ++a) {
      if (test(s, a)) {
        cost_[a] = 0;
        queue.emplace(0, a);
      }
    }
    auto fire = [&](std::uint32_t m) {
      const std::uint64_t c = 1 + accumulated_[m];
      for (const std::uint32_t a : macros_[m].second.relaxed_adds) {
        if (c < cost_[a]) {
          cost_[a] = c;
          supporter_[a] = m;
          queue.emplace(c, a);
        }
      }
    };
    for (std::uint32_t m = 0; m < macros_.size(); ++m) {
      missing_[m] = static_cast<std::uint32_t>(macros_[m].second.relaxed_needs.size());
      if (missing_[m] == 0) fire(m);
    }
    std::vector<bool> done(task_.atoms.size(), false);
    while (!queue.empty()) {
      const auto [c, a] = queue.top();
      queue.pop();
      if (done[a] || c != cost_[a]) continue;
      done[a] = true;
      for (const std::uint32_t m : needed_by_[a]) {
        accumulated_[m] += c;
        if (--missing_[m] == 0) fire(m);
      }
    }
    const ground::Conjunction* best = nullptr;
    std::uint64_t best_sum = kInf;
    for (const ground::Conjunction& g : goals_) {
      std::uint64_t sum = 0;
      for (const Literal& l : g.literals) {
        if (!l.positive) continue;
        sum = cost_[l.atom.index()] >= kInf || sum >= kInf ? kInf : sum + cost_[l.atom.index()];
      }
      if (sum < best_sum) {
        best_sum = sum;
        best = &g;
      }
    }
    if (best == nullptr) return std::nullopt;
    best_goal_ = best;
    return best_sum;
  }

  // After heuristic(s): the macros of the relaxed plan read off h_add's best supporters, marked
  // in helpful_ (FF's helpful actions are those of them that apply in s); returns their number
  // (the FF heuristic).
  std::uint64_t mark_relaxed_plan() {
    std::uint64_t size = 0;
    helpful_.assign(macros_.size(), false);
    std::vector<bool> visited(task_.atoms.size(), false);
    std::vector<std::uint32_t> stack;
    for (const Literal& l : best_goal_->literals) {
      if (l.positive) stack.push_back(l.atom.value);
    }
    while (!stack.empty()) {
      const std::uint32_t a = stack.back();
      stack.pop_back();
      if (visited[a]) continue;
      visited[a] = true;
      const std::uint32_t m = supporter_[a];
      if (cost_[a] == 0 || m == UINT32_MAX || helpful_[m]) continue;
      helpful_[m] = true;
      ++size;
      for (const std::uint32_t need : macros_[m].second.relaxed_needs) stack.push_back(need);
    }
    return size;
  }

  const ground::GroundTask& task_;
  SequentialSearchLimits limits_;
  std::vector<std::pair<std::uint32_t, MacroAction>> macros_;  // (action, macro)
  std::vector<std::vector<std::uint32_t>> needed_by_;          // by atom: macros needing it
  Applicable applicable_;
  std::vector<ground::Conjunction> goals_;  // what the current search must reach
  const ground::Conjunction* best_goal_ = nullptr;  // the disjunct of goals_ heuristic() chose
  std::vector<std::uint32_t> supporter_;  // by atom: the macro that gave it its h_add cost
  std::vector<bool> helpful_;             // by macro: in the last relaxed plan
  std::vector<std::uint64_t> cost_;
  std::vector<std::uint32_t> missing_;
  std::vector<std::uint64_t> accumulated_;
};

}  // namespace

std::optional<std::vector<ground::ActionId>> find_sequential_plan(const ground::GroundTask& task,
                                                                   const SequentialSearchLimits& limits) {
  if (!searchable(task) || task.goal.empty()) return std::nullopt;
  return Search(task, limits).run();
}

TimedPlan earliest_schedule(const ground::GroundTask& task, const std::vector<ground::ActionId>& actions,
                            std::int64_t epsilon_units) {
  const std::vector<encodings::UnitDuration> durations = encodings::unit_durations(task);
  const std::vector<std::vector<encodings::AtomTouch>> touches = encodings::atom_touches(task);
  // By atom and role (read, add, delete): the latest time an event so placed touched it so.
  std::vector<std::array<std::int64_t, 3>> latest(task.atoms.size(), {INT64_MIN, INT64_MIN, INT64_MIN});
  const std::array<std::uint8_t, 3> roles{encodings::kRead, encodings::kAdd, encodings::kDelete};
  std::vector<std::int64_t> last_end(task.actions.size(), INT64_MIN);
  // The earliest time an event touching like `list` may happen: an ε after every earlier touch of
  // another kind (two touches interfere unless both only read, only add or only delete).
  auto after_interfering = [&](const std::vector<encodings::AtomTouch>& list) {
    std::int64_t t = 0;
    for (const encodings::AtomTouch& touch : list) {
      for (std::size_t r = 0; r < 3; ++r) {
        if (touch.roles == roles[r] || latest[touch.atom][r] == INT64_MIN) continue;
        t = std::max(t, latest[touch.atom][r] + epsilon_units);
      }
    }
    return t;
  };
  auto place = [&](const std::vector<encodings::AtomTouch>& list, std::int64_t at) {
    for (const encodings::AtomTouch& touch : list) {
      for (std::size_t r = 0; r < 3; ++r) {
        if ((touch.roles & roles[r]) != 0) latest[touch.atom][r] = std::max(latest[touch.atom][r], at);
      }
    }
  };
  TimedPlan plan;
  for (const ground::ActionId a : actions) {
    const GroundAction& action = task.action(a);
    const std::int64_t d = action.durative ? durations[a.index()].lower : 0;
    const auto& at_start = touches[action.start.index()];
    std::int64_t start = after_interfering(at_start);
    if (last_end[a.index()] != INT64_MIN) start = std::max(start, last_end[a.index()] + epsilon_units);
    if (action.durative) start = std::max(start, after_interfering(touches[action.end.index()]) - d);
    place(at_start, start);
    if (action.durative) place(touches[action.end.index()], start + d);
    last_end[a.index()] = start + d;
    plan.steps.push_back({a, start, d});
    plan.makespan = std::max(plan.makespan, start + d);
  }
  std::stable_sort(plan.steps.begin(), plan.steps.end(),
                   [](const TimedStep& x, const TimedStep& y) { return x.start < y.start; });
  return plan;
}

}  // namespace dartplan::solve
