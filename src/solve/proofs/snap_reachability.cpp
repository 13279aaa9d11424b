#include "snap_reachability.hpp"

#include <algorithm>
#include <cstring>
#include <deque>
#include <string>
#include <unordered_map>
#include <unordered_set>

namespace dartplan::solve::proofs {

namespace {

using Kind = ground::Happening::Kind;
constexpr std::uint32_t kMany = SnapState::kManyTimes;
using State = SnapState;

class Explorer {
 public:
  Explorer(const ProjectedTask& task, const ReachabilityLimits& limits)
      : task_(task), limits_(limits), words_((task.atoms.size() + 63) / 64) {}

  Reachability run() {
    State initial{std::vector<std::uint64_t>(words_, 0), {}};
    for (const std::uint32_t a : task_.initial) initial.set(a, true);
    if (!offer(initial)) return result(Reachability::Verdict::kGoalReachable);
    std::uint64_t expanded = 0;
    while (!queue_empty()) {
      if (seen_.size() > limits_.max_states) return result(Reachability::Verdict::kGaveUp);
      if ((++expanded % 256) == 0 && ((limits_.stop != nullptr && limits_.stop->load()) ||
                                      std::chrono::steady_clock::now() >= limits_.until)) {
        return result(Reachability::Verdict::kGaveUp);
      }
      from_ = pop();
      const State state = decode(from_);
      if (!expand(state)) return reached_goal();
    }
    Reachability all = result(Reachability::Verdict::kGoalUnreachable);
    if (limits_.keep_states) {
      all.reached.reserve(seen_.size());
      for (const std::string& key : seen_) all.reached.push_back(decode(key));
    }
    return all;
  }

 private:
  Reachability result(Reachability::Verdict verdict) const { return {verdict, seen_.size(), {}, {}}; }

  // The goal was offered from `from_` by `snap_`: the snaps back to the start, in order.
  Reachability reached_goal() const {
    Reachability r = result(Reachability::Verdict::kGoalReachable);
    if (!limits_.keep_path) return r;
    r.path.push_back(snap_);
    for (auto it = parents_.find(from_); it != parents_.end(); it = parents_.find(it->second.first)) r.path.push_back(it->second.second);
    std::reverse(r.path.begin(), r.path.end());
    return r;
  }

  bool holds(const LocalConjunction& c, const State& s) const {
    return std::all_of(c.need_true.begin(), c.need_true.end(), [&](std::uint32_t a) { return s.has(a); }) &&
           std::none_of(c.need_false.begin(), c.need_false.end(), [&](std::uint32_t a) { return s.has(a); });
  }

  // The goal's literals still missing in the closest disjunct; 0 when it holds.
  std::size_t missing(const State& s) const {
    std::size_t best = SIZE_MAX;
    for (const LocalConjunction& g : task_.goal) {
      std::size_t m = 0;
      for (const std::uint32_t a : g.need_true) m += s.has(a) ? 0 : 1;
      for (const std::uint32_t a : g.need_false) m += s.has(a) ? 1 : 0;
      best = std::min(best, m);
    }
    return best;
  }

  bool invariants_hold(const State& s) const {
    return std::all_of(s.running.begin(), s.running.end(),
                       [&](std::uint32_t r) { return holds(task_.invariants[r & ~kMany], s); });
  }

  static void apply(const SnapRule& snap, State& s) {
    for (const std::uint32_t a : snap.deletes) s.set(a, false);
    for (const std::uint32_t a : snap.adds) s.set(a, true);
  }

  // False once the goal is reached.
  bool expand(const State& state) {
    for (std::uint32_t i = 0; i < task_.snaps.size(); ++i) {
      const SnapRule& snap = task_.snaps[i];
      if (snap.kind == Kind::kEnd || !holds(snap.condition, state)) continue;
      snap_ = i;
      State next = state;
      apply(snap, next);
      if (snap.kind == Kind::kStart) start_running(next.running, snap.durative);
      if (invariants_hold(next) && !offer(next)) return false;
    }
    for (std::size_t i = 0; i < state.running.size(); ++i) {
      const std::uint32_t r = state.running[i] & ~kMany;
      const SnapRule& end = task_.snaps[task_.end_of[r]];
      if (!holds(end.condition, state)) continue;
      snap_ = task_.end_of[r];
      State next = state;
      apply(end, next);
      if ((state.running[i] & kMany) != 0) {
        next.running[i] = r;  // once left, or still more than once
        if (invariants_hold(next) && !offer(next)) return false;
        next.running[i] = r | kMany;
        if (invariants_hold(next) && !offer(next)) return false;
      } else {
        next.running.erase(next.running.begin() + static_cast<std::ptrdiff_t>(i));
        if (invariants_hold(next) && !offer(next)) return false;
      }
    }
    return true;
  }

  static void start_running(std::vector<std::uint32_t>& running, std::uint32_t r) {
    const auto it = std::lower_bound(running.begin(), running.end(), r,
                                     [](std::uint32_t entry, std::uint32_t value) { return (entry & ~kMany) < value; });
    if (it != running.end() && (*it & ~kMany) == r) {
      *it |= kMany;
    } else {
      running.insert(it, r);
    }
  }

  // Queues a state not seen before; false if it is a goal state.
  bool offer(const State& s) {
    const std::size_t m = missing(s);
    if (m == 0 && s.running.empty()) return false;
    std::string key = encode(s);
    if (!seen_.insert(key).second) return true;
    if (limits_.keep_path && !from_.empty()) parents_.emplace(key, std::pair{from_, snap_});
    if (buckets_.size() <= m) buckets_.resize(m + 1);
    buckets_[m].push_back(std::move(key));
    return true;
  }

  bool queue_empty() const {
    return std::all_of(buckets_.begin(), buckets_.end(), [](const std::deque<std::string>& b) { return b.empty(); });
  }
  std::string pop() {
    for (std::deque<std::string>& b : buckets_) {
      if (b.empty()) continue;
      std::string key = std::move(b.front());
      b.pop_front();
      return key;
    }
    return {};
  }

  std::string encode(const State& s) const {
    std::string key(s.atoms.size() * 8 + s.running.size() * 4, '\0');
    std::memcpy(key.data(), s.atoms.data(), s.atoms.size() * 8);
    if (!s.running.empty()) std::memcpy(key.data() + s.atoms.size() * 8, s.running.data(), s.running.size() * 4);
    return key;
  }
  State decode(const std::string& key) const {
    State s{std::vector<std::uint64_t>(words_, 0), std::vector<std::uint32_t>((key.size() - words_ * 8) / 4)};
    std::memcpy(s.atoms.data(), key.data(), words_ * 8);
    if (!s.running.empty()) std::memcpy(s.running.data(), key.data() + words_ * 8, s.running.size() * 4);
    return s;
  }

  const ProjectedTask& task_;
  const ReachabilityLimits& limits_;
  std::size_t words_;
  std::unordered_set<std::string> seen_;
  std::string from_;  // the state being expanded ("" before the first)
  std::uint32_t snap_ = 0;  // the snap being applied to it
  std::unordered_map<std::string, std::pair<std::string, std::uint32_t>> parents_;  // with keep_path
  std::vector<std::deque<std::string>> buckets_;
};

}  // namespace

Reachability explore_snap_sequences(const ProjectedTask& task, const ReachabilityLimits& limits) {
  return Explorer(task, limits).run();
}

}  // namespace dartplan::solve::proofs
