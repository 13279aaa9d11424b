#include "object_positions.hpp"

#include <algorithm>
#include <map>
#include <queue>

#include "dartplan/solve/lower_bound.hpp"

namespace dartplan::solve {

namespace {

using ground::ActionId;
using ground::AtomId;
using ground::HappeningId;
using Writers = ground::AtomWriters;

bool requires_at_start(const ground::Happening& start, AtomId atom) {
  return std::any_of(start.condition.literals.begin(), start.condition.literals.end(),
                     [&](const ground::Literal& l) { return l.positive && l.atom == atom; });
}

// `local` maps atoms to positions: kNoPosition outside the group, and so again on return.
std::optional<Positions> positions_of(const ground::GroundTask& task, const IdVector<AtomId, Writers>& writers,
                                   const IdVector<ActionId, ground::UnitDuration>& durations, const std::vector<AtomId>& group,
                                   IdVector<AtomId, std::uint32_t>& local) {
  for (std::uint32_t i = 0; i < group.size(); ++i) local[group[i]] = i;
  struct Reset {  // of the group, which the returned positions' atoms are moved from
    const std::vector<AtomId>& atoms;
    IdVector<AtomId, std::uint32_t>& local;
    ~Reset() {
      for (const AtomId a : atoms) local[a] = kNoPosition;
    }
  } reset{group, local};
  Positions out;
  out.atoms = group;
  std::size_t initially = 0;
  for (const AtomId a : task.initial_atoms) {
    if (local[a] != kNoPosition) {
      ++initially;
      out.initial = local[a];
    }
  }
  if (initially > 1) return std::nullopt;
  std::vector<ActionId> adding;
  for (const AtomId a : out.atoms) {
    if (writers[a].irregular) return std::nullopt;
    for (const HappeningId h : writers[a].adders) adding.push_back(task.happening(h).action);
  }
  std::sort(adding.begin(), adding.end());
  adding.erase(std::unique(adding.begin(), adding.end()), adding.end());
  out.leaving.resize(out.atoms.size());
  out.entering.resize(out.atoms.size());
  for (const ActionId id : adding) {
    const ground::GroundAction& action = task.action(id);
    const ground::Happening& start = task.happening(action.start);
    std::uint32_t from = kNoPosition;
    for (const AtomId d : start.effects.deletes) {
      if (local[d] != kNoPosition && requires_at_start(start, d)) from = local[d];
    }
    std::vector<Move> found;
    for (const HappeningId h : {action.start, action.end}) {
      if (h == action.end && !action.durative) break;
      for (const AtomId a : task.happening(h).effects.adds) {
        if (local[a] == kNoPosition) continue;
        if (from == kNoPosition) return std::nullopt;
        found.push_back({id, from, local[a], h == action.start ? 0 : durations[id].lower, h != action.start});
      }
    }
    if (found.size() != 1) return std::nullopt;  // two positions at once
    const auto index = static_cast<std::uint32_t>(out.moves.size());
    out.leaving[found.front().from].push_back(index);
    out.entering[found.front().to].push_back(index);
    out.moves.push_back(found.front());
  }
  return out;
}

// Dijkstra over the moves, from the times already in `out`, each move costing an ε (to read
// where it starts) and its delay: backwards over the moves entering a position, or forwards over
// those leaving it.
void spread(const Positions& p, std::vector<std::int64_t>& out, bool backwards, std::int64_t epsilon) {
  using Item = std::pair<std::int64_t, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (std::uint32_t at = 0; at < out.size(); ++at) {
    if (out[at] != kNever) queue.emplace(out[at], at);
  }
  while (!queue.empty()) {
    const auto [t, at] = queue.top();
    queue.pop();
    if (out[at] != t) continue;
    for (const std::uint32_t i : backwards ? p.entering[at] : p.leaving[at]) {
      const Move& m = p.moves[i];
      const std::uint32_t next = backwards ? m.from : m.to;
      const std::int64_t reached = t + epsilon + m.delay;
      if (reached < out[next]) {
        out[next] = reached;
        queue.emplace(reached, next);
      }
    }
  }
}

std::vector<std::int64_t> time_to(const Positions& p, std::uint32_t goal, std::int64_t epsilon) {
  std::vector<std::int64_t> out(p.atoms.size(), kNever);
  out[goal] = 0;
  spread(p, out, true, epsilon);
  return out;
}

}  // namespace

std::vector<PositionTarget> position_targets(const ground::GroundTask& task, const IdVector<AtomId, Writers>& writers,
                                             const IdVector<ActionId, ground::UnitDuration>& durations,
                                             std::int64_t epsilon_units) {
  std::vector<PositionTarget> targets;
  if (task.goal.size() != 1) return targets;
  // The atoms of each (predicate, first object) a positive goal literal names, in one pass over
  // the atoms: a pass per goal literal was 2 s of the paper suite's VL3 (300 goals, 110 k atoms).
  using Key = std::pair<pddl::PredicateId, pddl::ObjectId>;
  std::map<Key, std::vector<AtomId>> groups;
  std::vector<std::pair<Key, const ground::Literal*>> wanted;  // in the goal's order, each key once
  for (const ground::Literal& l : task.goal.front().literals) {
    const ground::GroundAtom& atom = task.atom(l.atom);
    if (!l.positive || atom.args.empty()) continue;
    const Key key{atom.predicate, atom.args.front()};
    if (groups.emplace(key, std::vector<AtomId>{}).second) wanted.emplace_back(key, &l);
  }
  for (const AtomId a : task.atoms.ids()) {
    const ground::GroundAtom& atom = task.atom(a);
    if (atom.args.empty()) continue;
    if (const auto it = groups.find(Key{atom.predicate, atom.args.front()}); it != groups.end()) it->second.push_back(a);
  }
  IdVector<AtomId, std::uint32_t> local(task.atoms.size(), kNoPosition);
  for (const auto& [key, literal] : wanted) {
    const std::vector<AtomId>& group = groups[key];
    const auto goal = static_cast<std::uint32_t>(std::find(group.begin(), group.end(), literal->atom) - group.begin());
    std::optional<Positions> p = positions_of(task, writers, durations, group, local);
    if (!p) continue;
    PositionTarget& t = targets.emplace_back(PositionTarget{std::move(*p), goal, literal->atom, {}});
    t.time_to_goal = time_to(t.positions, t.goal, epsilon_units);
  }
  return targets;
}

std::vector<std::int64_t> times_after(const Positions& p, const std::vector<std::uint32_t>& from, std::int64_t epsilon) {
  std::vector<std::int64_t> out(p.atoms.size(), kNever);
  for (const std::uint32_t i : from) out[p.moves[i].to] = std::min(out[p.moves[i].to], p.moves[i].delay);
  spread(p, out, false, epsilon);
  return out;
}

std::optional<std::vector<std::uint32_t>> some_way(const Positions& p, std::uint32_t goal) {
  if (p.initial == kNoPosition) return std::nullopt;
  std::vector<std::uint32_t> via(p.atoms.size(), kNoPosition);  // the move that first reached a position
  std::vector<bool> seen(p.atoms.size(), false);
  std::vector<std::uint32_t> queue{p.initial};
  seen[p.initial] = true;
  for (std::size_t next = 0; next < queue.size() && !seen[goal]; ++next) {
    for (const std::uint32_t i : p.leaving[queue[next]]) {
      const std::uint32_t to = p.moves[i].to;
      if (seen[to]) continue;
      seen[to] = true;
      via[to] = i;
      queue.push_back(to);
    }
  }
  if (!seen[goal]) return std::nullopt;
  std::vector<std::uint32_t> way;
  for (std::uint32_t at = goal; at != p.initial; at = p.moves[via[at]].from) way.push_back(via[at]);
  return way;
}

bool reachable_without(const Positions& p, std::uint32_t goal, const IdVector<ActionId, bool>& banned,
                       std::vector<bool>& seen, std::vector<std::uint32_t>& stack) {
  if (p.initial == kNoPosition) return false;
  std::fill(seen.begin(), seen.begin() + static_cast<std::ptrdiff_t>(p.atoms.size()), false);
  stack.assign(1, p.initial);
  seen[p.initial] = true;
  while (!stack.empty()) {
    const std::uint32_t at = stack.back();
    stack.pop_back();
    if (at == goal) return true;
    for (const std::uint32_t i : p.leaving[at]) {
      const Move& m = p.moves[i];
      if (!banned[m.action] && !seen[m.to]) {
        seen[m.to] = true;
        stack.push_back(m.to);
      }
    }
  }
  return false;
}

}  // namespace dartplan::solve
