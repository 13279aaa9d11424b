#include "dartplan/solve/lower_bound.hpp"

#include <algorithm>
#include <cstdint>
#include <queue>
#include <set>
#include <tuple>

#include "dartplan/ground/unary_resources.hpp"
#include "dartplan/ground/unit_durations.hpp"

namespace dartplan::solve {

namespace {

using ground::ActionId;
using ground::AtomId;
using ground::HappeningId;
using ground::UnaryResource;
using Writers = ground::AtomWriters;

bool requires_at_start(const ground::Happening& start, AtomId atom) {
  return std::any_of(start.condition.literals.begin(), start.condition.literals.end(),
                     [&](const ground::Literal& l) { return l.positive && l.atom == atom; });
}

constexpr std::uint32_t kNone = UINT32_MAX;

// An object's position: the atoms of one predicate with the object first, of which at most one
// holds at any time, because every happening that adds one belongs to an action whose start
// needs one and deletes it (a train's `train-at`). Moves are the edges between positions, which
// are numbered from 0 in `atoms`.
struct Move {
  ActionId action;
  std::uint32_t from;
  std::uint32_t to;
  std::int64_t delay;  // from the action's start to the add of `to`
};

struct Positions {
  std::vector<AtomId> atoms;
  std::vector<Move> moves;
  std::uint32_t initial = kNone;
  // The moves (indices) leaving and entering each position: a scan of every move per position
  // visited was nine tenths of this bound on the paper suite's 74-train networks (5 s).
  std::vector<std::vector<std::uint32_t>> leaving, entering;
};

// `local` maps atoms to positions: kNone outside the group, and so again on return.
std::optional<Positions> positions(const ground::GroundTask& task, const IdVector<AtomId, Writers>& writers,
                                   const IdVector<ActionId, ground::UnitDuration>& durations, const std::vector<AtomId>& group,
                                   IdVector<AtomId, std::uint32_t>& local) {
  for (std::uint32_t i = 0; i < group.size(); ++i) local[group[i]] = i;
  struct Reset {  // of the group, which the returned positions' atoms are moved from
    const std::vector<AtomId>& atoms;
    IdVector<AtomId, std::uint32_t>& local;
    ~Reset() {
      for (const AtomId a : atoms) local[a] = kNone;
    }
  } reset{group, local};
  Positions out;
  out.atoms = group;
  std::size_t initially = 0;
  for (const AtomId a : task.initial_atoms) {
    if (local[a] != kNone) {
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
    std::uint32_t from = kNone;
    for (const AtomId d : start.effects.deletes) {
      if (local[d] != kNone && requires_at_start(start, d)) from = local[d];
    }
    std::vector<Move> found;
    for (const HappeningId h : {action.start, action.end}) {
      if (h == action.end && !action.durative) break;
      for (const AtomId a : task.happening(h).effects.adds) {
        if (local[a] == kNone) continue;
        if (from == kNone) return std::nullopt;
        found.push_back({id, from, local[a], h == action.start ? 0 : durations[id].lower});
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

// A way of moves from the initial position to `goal` (the fewest), or nothing if there is none.
std::optional<std::vector<std::uint32_t>> some_way(const Positions& p, std::uint32_t goal) {
  if (p.initial == kNone) return std::nullopt;
  std::vector<std::uint32_t> via(p.atoms.size(), kNone);  // the move that first reached a position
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

// Whether `goal` can be reached from the initial position without the moves `banned` marks.
// `seen` is scratch of a size at least the positions'.
bool reachable_without(const Positions& p, std::uint32_t goal, const IdVector<ActionId, bool>& banned,
                       std::vector<bool>& seen, std::vector<std::uint32_t>& stack) {
  if (p.initial == kNone) return false;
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

// The least time from each position being reached to `goal` being reached (kNever if it cannot
// lead there): each move starts an ε after its position was reached (it reads it) and reaches
// the next after its delay.
std::vector<std::int64_t> time_to(const Positions& p, std::uint32_t goal, std::int64_t epsilon) {
  std::vector<std::int64_t> out(p.atoms.size(), kNever);
  out[goal] = 0;
  using Item = std::pair<std::int64_t, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  queue.emplace(0, goal);
  while (!queue.empty()) {
    const auto [t, at] = queue.top();
    queue.pop();
    if (out[at] != t) continue;
    for (const std::uint32_t i : p.entering[at]) {
      const Move& m = p.moves[i];
      const std::int64_t before = t + epsilon + m.delay;
      if (before < out[m.from]) {
        out[m.from] = before;
        queue.emplace(before, m.from);
      }
    }
  }
  return out;
}

// One object's use of a resource that every plan needs: Jackson's release, processing and tail.
struct Job {
  std::vector<ActionId> holders;  // each once
  std::int64_t release = kNever;
  std::int64_t processing = kNever;
  std::int64_t tail = kNever;
};

// The one-machine bound of jobs run one at a time, an ε apart: for the jobs released no earlier
// than one job's release and with tails no shorter than another's, that release, their
// processing and gaps, and that tail. Taken by tail, longest first, the jobs released late
// enough give every such set as a prefix (ties included at the last of them; a prefix that
// splits a tie is a smaller set, whose bound is no larger): O(J²), not J³.
std::int64_t one_machine_bound(std::vector<Job> jobs, std::int64_t epsilon) {
  std::sort(jobs.begin(), jobs.end(), [](const Job& a, const Job& b) { return a.tail > b.tail; });
  std::int64_t best = 0;
  for (const Job& a : jobs) {
    std::int64_t work = 0;
    std::int64_t count = 0;
    for (const Job& j : jobs) {
      if (j.release < a.release) continue;
      work += j.processing;
      ++count;
      best = std::max(best, a.release + work + (count - 1) * epsilon + j.tail);
    }
  }
  return best;
}

}  // namespace

std::optional<ResourceBound> resource_lower_bound(const ground::GroundTask& task,
                                                  const IdVector<HappeningId, std::int64_t>& earliest,
                                                  std::int64_t epsilon_units, std::uint64_t budget) {
  if (task.goal.size() != 1) return std::nullopt;
  const IdVector<AtomId, Writers> writers = ground::atom_writers(task);
  const std::vector<UnaryResource> resources = ground::unary_resources(task, writers);
  if (resources.empty()) return std::nullopt;
  const IdVector<ActionId, ground::UnitDuration> durations = ground::unit_durations(task);
  IdVector<ActionId, std::vector<std::uint32_t>> resources_of(task.actions.size());
  for (std::uint32_t r = 0; r < resources.size(); ++r) {
    for (const ActionId a : resources[r].holders) resources_of[a].push_back(r);
  }

  // Each goal atom that is an object's position: the object's positions and its way there.
  struct Target {
    Positions positions;
    std::uint32_t goal;
    AtomId goal_atom;
    std::vector<std::int64_t> time_to_goal;
  };
  std::vector<Target> targets;
  // The targets each resource may give a job: those with a holder on one way to their goal, as
  // any set of moves that cuts every way has one there (all those with a holder if there is no
  // way). Each resource's targets in increasing order.
  std::vector<std::vector<std::uint32_t>> candidates(resources.size());
  // Each action's moves, as (target, move) pairs.
  IdVector<ActionId, std::vector<std::pair<std::uint32_t, std::uint32_t>>> moves_of(task.actions.size());
  IdVector<AtomId, std::uint32_t> local(task.atoms.size(), kNone);
  std::set<std::pair<pddl::PredicateId, pddl::ObjectId>> tried;
  for (const ground::Literal& l : task.goal.front().literals) {
    const ground::GroundAtom& atom = task.atom(l.atom);
    if (!l.positive || atom.args.empty() || !tried.insert({atom.predicate, atom.args.front()}).second) continue;
    std::vector<AtomId> group;
    std::uint32_t goal = kNone;
    for (const AtomId a : task.atoms.ids()) {
      if (task.atom(a).predicate != atom.predicate || task.atom(a).args.front() != atom.args.front()) continue;
      if (a == l.atom) goal = static_cast<std::uint32_t>(group.size());
      group.push_back(a);
    }
    std::optional<Positions> p = positions(task, writers, durations, group, local);
    if (!p) continue;
    const auto index = static_cast<std::uint32_t>(targets.size());
    Target& t = targets.emplace_back(Target{std::move(*p), goal, l.atom, {}});
    t.time_to_goal = time_to(t.positions, t.goal, epsilon_units);
    const std::optional<std::vector<std::uint32_t>> way = some_way(t.positions, t.goal);
    std::vector<std::uint32_t> held;
    for (std::uint32_t m = 0; m < t.positions.moves.size(); ++m) {
      const ActionId action = t.positions.moves[m].action;
      moves_of[action].emplace_back(index, m);
      if (!way) held.insert(held.end(), resources_of[action].begin(), resources_of[action].end());
    }
    if (way) {
      for (const std::uint32_t m : *way) {
        const ActionId action = t.positions.moves[m].action;
        held.insert(held.end(), resources_of[action].begin(), resources_of[action].end());
      }
    }
    std::sort(held.begin(), held.end());
    held.erase(std::unique(held.begin(), held.end()), held.end());
    for (const std::uint32_t r : held) candidates[r].push_back(index);
  }
  IdVector<AtomId, bool> initially(task.atoms.size(), false);
  for (const AtomId a : task.initial_atoms) initially[a] = true;
  std::size_t most_positions = 0;
  for (const Target& t : targets) most_positions = std::max(most_positions, t.positions.atoms.size());
  std::vector<bool> seen(most_positions);
  std::vector<std::uint32_t> stack;
  std::vector<std::vector<std::uint32_t>> held_moves(targets.size());  // per target, this resource's
  std::uint64_t work = 0;
  std::optional<ResourceBound> best;
  IdVector<ActionId, bool> holding(task.actions.size(), false);
  for (std::uint32_t r = 0; r < resources.size(); ++r) {
    const UnaryResource& resource = resources[r];
    // The resource's holders, marked for this resource only.
    if (r > 0) {
      for (const ActionId a : resources[r - 1].holders) holding[a] = false;
    }
    for (const ActionId a : resource.holders) holding[a] = true;
    for (const std::uint32_t t : candidates[r]) held_moves[t].clear();
    for (const ActionId a : resource.holders) {
      for (const auto& [t, m] : moves_of[a]) held_moves[t].push_back(m);
    }
    work += resource.holders.size() + 1;
    std::vector<Job> jobs;
    std::set<ActionId> claimed;
    std::set<AtomId> positioned;  // goal atoms with a job as an object's position
    bool shared = false;
    for (const std::uint32_t index : candidates[r]) {
      const Target& t = targets[index];
      work += t.positions.moves.size() * 2 + 1;
      if (work > budget) return best;
      if (held_moves[index].empty() || reachable_without(t.positions, t.goal, holding, seen, stack)) continue;
      Job job;
      for (const std::uint32_t i : held_moves[index]) {
        const Move& m = t.positions.moves[i];
        job.holders.push_back(m.action);
        const std::int64_t to_goal = t.time_to_goal[m.to];
        if (to_goal == kNever) continue;  // a move that cannot lead to the goal
        job.release = std::min(job.release, earliest[task.action(m.action).start]);
        job.processing = std::min(job.processing, durations[m.action].lower);
        // After the holder's end: the way on from where the move led, less what of it the
        // holder itself may have covered.
        job.tail = std::min(job.tail, std::max<std::int64_t>(0, to_goal - (durations[m.action].upper - m.delay)));
      }
      if (job.release == kNever || job.processing == kNever || job.tail == kNever) continue;
      for (const ActionId a : job.holders) shared = shared || !claimed.insert(a).second;
      jobs.push_back(std::move(job));
      positioned.insert(t.goal_atom);
    }
    // A goal atom false at the start that only holders add (a fuse mended while the one hand is
    // busy): some holder runs for it. Its tail is 0: the makespan covers the holder's end.
    for (const ground::Literal& l : task.goal.front().literals) {
      const Writers& w = writers[l.atom];
      if (!l.positive || initially[l.atom] || w.irregular || w.adders.empty() || positioned.count(l.atom) != 0U) continue;
      Job job;
      for (const HappeningId h : w.adders) job.holders.push_back(task.happening(h).action);
      std::sort(job.holders.begin(), job.holders.end());
      job.holders.erase(std::unique(job.holders.begin(), job.holders.end()), job.holders.end());
      if (!std::all_of(job.holders.begin(), job.holders.end(), [&](ActionId a) { return holding[a]; })) continue;
      job.tail = 0;
      for (const ActionId a : job.holders) {
        job.release = std::min(job.release, earliest[task.action(a).start]);
        job.processing = std::min(job.processing, durations[a].lower);
      }
      work += job.holders.size() + 1;
      if (work > budget) return best;
      if (job.release == kNever || job.processing == kNever) continue;
      for (const ActionId a : job.holders) shared = shared || !claimed.insert(a).second;
      jobs.push_back(std::move(job));
    }
    // A holder that moves two objects at once could serve two jobs: their work is not additive.
    if (shared || jobs.size() < 2) continue;
    const std::size_t count = jobs.size();
    const std::int64_t bound = one_machine_bound(std::move(jobs), epsilon_units);
    if (!best || bound > best->makespan) best = ResourceBound{bound, resource.atoms, count};
  }
  return best;
}

}  // namespace dartplan::solve
