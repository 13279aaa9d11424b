#include "relaxed_heuristic.hpp"

#include <algorithm>
#include <functional>
#include <queue>

namespace dartplan::solve::search {

using ground::AtomId;

std::optional<std::pair<const ground::Conjunction*, std::uint64_t>> RelaxedHeuristic::evaluate(
    const State& s, const std::vector<ground::Conjunction>& goals) {
  const IdVector<MacroId, MacroAction>& macros = task_.macros();
  const std::size_t facts = task_.relaxed_facts();
  state_ = &s;
  atoms_ = task_.task().atoms.size();
  if (cost_.size() != facts) {
    cost_.assign(facts, kInfinite);
    supporter_.assign(facts, std::nullopt);
  }
  for (const AtomId a : reached_) {
    cost_[a] = kInfinite;
    supporter_[a] = std::nullopt;
  }
  reached_.clear();
  counts_.lacking(s, missing_);
  accumulated_.assign(macros.size(), 0);
  // The state's atoms cost nothing; the numeric facts holding there are written as such.
  for (const AtomId a : task_.numeric_facts_holding(s)) {
    cost_[a] = 0;
    reached_.push_back(a);
  }
  CostQueue& queue = queue_;
  queue.clear();
  auto fire = [&](MacroId m) {
    const std::uint64_t c = 1 + accumulated_[m];
    for (const AtomId a : macros[m].relaxed_adds) {
      if (c < cost_[a] && !holds(a)) {
        if (cost_[a] == kInfinite) reached_.push_back(a);
        cost_[a] = c;
        supporter_[a] = m;
        queue.push(c, a.index());
      }
    }
  };
  for (const MacroId m : macros.ids()) {
    if (missing_[m] == 0) fire(m);
  }
  // Once every goal atom has its final cost, the rest of the graph changes no estimate: the
  // relaxed plan is read off supporters of atoms cheaper than the goal's, all final by then.
  const std::vector<AtomId> wanted = goal_atoms_lacking(goals, [this](AtomId a) { return holds(a); });
  std::size_t unsettled = wanted.size();
  // Each atom enters the queue at most once per cost (strictly cheaper each time): the entry
  // with its final cost settles it.
  while (unsettled > 0) {
    const std::optional<std::pair<std::uint64_t, std::size_t>> next = queue.pop();
    if (!next) break;
    const auto [c, index] = *next;
    const AtomId a{index};
    if (c != cost_[a]) continue;
    if (std::binary_search(wanted.begin(), wanted.end(), a)) --unsettled;
    for (const MacroId m : task_.needing(a)) {
      accumulated_[m] += c;
      if (--missing_[m] == 0) fire(m);
    }
  }
  const ground::Conjunction* best = nullptr;
  std::uint64_t best_sum = kInfinite;
  for (const ground::Conjunction& g : goals) {
    std::uint64_t sum = 0;
    for (const ground::Literal& l : g.literals) {
      if (!l.positive) continue;
      sum = cost(l.atom) >= kInfinite || sum >= kInfinite ? kInfinite : sum + cost(l.atom);
    }
    if (sum < best_sum) {
      best_sum = sum;
      best = &g;
    }
  }
  if (best == nullptr) return std::nullopt;
  return std::make_pair(best, best_sum);
}

void RelaxedHeuristic::CostQueue::clear() {
  for (std::size_t c = current_; c < buckets_.size(); ++c) buckets_[c].clear();
  current_ = 0;
  at_ = 0;
  pending_ = 0;
  beyond_ = {};
}

void RelaxedHeuristic::CostQueue::push(std::uint64_t cost, std::size_t atom) {
  ++pending_;
  if (cost >= kBuckets) {
    beyond_.emplace(cost, atom);
    return;
  }
  if (buckets_.size() <= cost) buckets_.resize(cost + 1);
  buckets_[cost].push_back(atom);
}

std::optional<std::pair<std::uint64_t, std::size_t>> RelaxedHeuristic::CostQueue::pop() {
  if (pending_ == 0) return std::nullopt;
  --pending_;
  // A bucket is complete when reached: every push is at a higher cost than the item popped
  // (a macro's cost is one more than the sum of its needs'), so it is sorted once, and the
  // order within a cost is the atom's, as a heap of (cost, atom) pops them.
  while (current_ < buckets_.size() && current_ < kBuckets) {
    std::vector<std::size_t>& bucket = buckets_[current_];
    if (at_ == 0) std::sort(bucket.begin(), bucket.end());
    if (at_ < bucket.size()) return std::make_pair(std::uint64_t{current_}, bucket[at_++]);
    bucket.clear();
    at_ = 0;
    ++current_;
  }
  const auto top = beyond_.top();
  beyond_.pop();
  return top;
}

std::optional<std::uint64_t> RelaxedHeuristic::h_add(const State& s, const std::vector<ground::Conjunction>& goals) {
  const auto estimate = evaluate(s, goals);
  if (!estimate) return std::nullopt;
  return estimate->second;
}

std::optional<std::uint64_t> RelaxedHeuristic::relaxed_plan(const State& s, const std::vector<ground::Conjunction>& goals,
                                                            IdVector<MacroId, bool>* marked, Marks marks) {
  const auto estimate = evaluate(s, goals);
  if (!estimate) return std::nullopt;
  IdVector<MacroId, bool> in_plan(task_.macros().size(), false);
  IdVector<AtomId, bool> visited(task_.relaxed_facts(), false);
  std::uint64_t size = 0;
  std::vector<AtomId> stack;
  for (const ground::Literal& l : estimate->first->literals) {
    if (l.positive) stack.push_back(l.atom);
  }
  while (!stack.empty()) {
    const AtomId a = stack.back();
    stack.pop_back();
    if (visited[a]) continue;
    visited[a] = true;
    const std::optional<MacroId> m = supporter_[a];
    if (cost(a) == 0 || !m || in_plan[*m]) continue;
    in_plan[*m] = true;
    ++size;
    for (const AtomId need : task_.macro(*m).relaxed_needs) stack.push_back(need);
  }
  if (marked == nullptr) return size;
  if (marks == Marks::kWholePlan) {
    *marked = std::move(in_plan);
  } else {
    IdVector<AtomId, bool> wanted(task_.relaxed_facts(), false);
    for (const ground::Literal& l : estimate->first->literals) {
      if (l.positive && cost(l.atom) == 1) wanted[l.atom] = true;
    }
    for (const MacroId m : task_.macros().ids()) {
      if (!in_plan[m]) continue;
      const std::vector<AtomId>& needs = task_.macro(m).relaxed_needs;
      if (!std::all_of(needs.begin(), needs.end(), [&](AtomId n) { return cost(n) <= 1; })) continue;
      for (const AtomId n : needs) wanted[n] = wanted[n] || cost(n) == 1;
    }
    IdVector<MacroId, bool> first(task_.macros().size(), false);
    for (const MacroId m : task_.macros().ids()) {
      const std::vector<AtomId>& adds = task_.macro(m).relaxed_adds;
      first[m] = in_plan[m] && std::any_of(adds.begin(), adds.end(), [&](AtomId a) { return wanted[a]; });
    }
    *marked = std::move(first);
  }
  return size;
}

}  // namespace dartplan::solve::search
