#include "dartplan/solve/lower_bound.hpp"

#include <algorithm>
#include <map>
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

// An object's position: the atoms of one predicate with the object first, of which at most one
// holds at any time, because every happening that adds one belongs to an action whose start
// needs one and deletes it (a train's `train-at`). Moves are the edges between positions.
struct Move {
  ActionId action;
  AtomId from;
  AtomId to;
  std::int64_t delay;  // from the action's start to the add of `to`
};

struct Positions {
  std::vector<AtomId> atoms;
  std::vector<Move> moves;
  std::optional<AtomId> initial;
  // The moves (indices) leaving and entering each position: a scan of every move per position
  // visited was nine tenths of this bound on the paper suite's 74-train networks (5 s).
  std::map<AtomId, std::vector<std::size_t>> leaving, entering;
};

std::optional<Positions> positions(const ground::GroundTask& task, const IdVector<AtomId, Writers>& writers,
                                   const IdVector<ActionId, ground::UnitDuration>& durations, std::vector<AtomId> group) {
  Positions out;
  out.atoms = std::move(group);
  const std::set<AtomId> members(out.atoms.begin(), out.atoms.end());
  std::size_t initially = 0;
  for (const AtomId a : task.initial_atoms) {
    if (members.count(a) != 0U) {
      ++initially;
      out.initial = a;
    }
  }
  if (initially > 1) return std::nullopt;
  std::set<ActionId> adding;
  for (const AtomId a : out.atoms) {
    if (writers[a].irregular) return std::nullopt;
    for (const HappeningId h : writers[a].adders) adding.insert(task.happening(h).action);
  }
  for (const ActionId id : adding) {
    const ground::GroundAction& action = task.action(id);
    const ground::Happening& start = task.happening(action.start);
    std::optional<AtomId> from;
    for (const AtomId d : start.effects.deletes) {
      if (members.count(d) != 0U && requires_at_start(start, d)) from = d;
    }
    std::vector<Move> found;
    for (const HappeningId h : {action.start, action.end}) {
      if (h == action.end && !action.durative) break;
      for (const AtomId a : task.happening(h).effects.adds) {
        if (members.count(a) == 0U) continue;
        if (!from) return std::nullopt;
        found.push_back({id, *from, a, h == action.start ? 0 : durations[id].lower});
      }
    }
    if (found.size() != 1) return std::nullopt;  // two positions at once
    out.leaving[found.front().from].push_back(out.moves.size());
    out.entering[found.front().to].push_back(out.moves.size());
    out.moves.push_back(found.front());
  }
  return out;
}

// Whether `goal` can be reached from the initial position without the moves `banned` marks.
bool reachable_without(const Positions& p, AtomId goal, const IdVector<ActionId, bool>& banned) {
  if (!p.initial) return false;
  std::set<AtomId> seen{*p.initial};
  std::vector<AtomId> stack{*p.initial};
  while (!stack.empty()) {
    const AtomId at = stack.back();
    stack.pop_back();
    if (at == goal) return true;
    const auto leaving = p.leaving.find(at);
    if (leaving == p.leaving.end()) continue;
    for (const std::size_t i : leaving->second) {
      const Move& m = p.moves[i];
      if (!banned[m.action] && seen.insert(m.to).second) stack.push_back(m.to);
    }
  }
  return false;
}

// The least time from each position being reached to `goal` being reached: each move starts an
// ε after its position was reached (it reads it) and reaches the next after its delay.
std::map<AtomId, std::int64_t> time_to(const Positions& p, AtomId goal, std::int64_t epsilon) {
  std::map<AtomId, std::int64_t> out{{goal, 0}};
  using Item = std::pair<std::int64_t, AtomId>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  queue.emplace(0, goal);
  while (!queue.empty()) {
    const auto [t, at] = queue.top();
    queue.pop();
    if (out[at] != t) continue;
    const auto entering = p.entering.find(at);
    if (entering == p.entering.end()) continue;
    for (const std::size_t i : entering->second) {
      const Move& m = p.moves[i];
      const std::int64_t before = t + epsilon + m.delay;
      const auto it = out.find(m.from);
      if (it == out.end() || before < it->second) {
        out[m.from] = before;
        queue.emplace(before, m.from);
      }
    }
  }
  return out;
}

// One object's use of a resource that every plan needs: Jackson's release, processing and tail.
struct Job {
  std::set<ActionId> holders;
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

  // Each goal atom that is an object's position: the object's positions and its way there.
  struct Target {
    Positions positions;
    AtomId goal;
    std::map<AtomId, std::int64_t> time_to_goal;
  };
  std::vector<Target> targets;
  std::set<std::pair<pddl::PredicateId, pddl::ObjectId>> tried;
  for (const ground::Literal& l : task.goal.front().literals) {
    const ground::GroundAtom& atom = task.atom(l.atom);
    if (!l.positive || atom.args.empty() || !tried.insert({atom.predicate, atom.args.front()}).second) continue;
    std::vector<AtomId> group;
    for (const AtomId a : task.atoms.ids()) {
      if (task.atom(a).predicate == atom.predicate && task.atom(a).args.front() == atom.args.front()) group.push_back(a);
    }
    if (std::optional<Positions> p = positions(task, writers, durations, std::move(group))) {
      Target& t = targets.emplace_back(Target{std::move(*p), l.atom, {}});
      t.time_to_goal = time_to(t.positions, t.goal, epsilon_units);
    }
  }
  IdVector<AtomId, bool> initially(task.atoms.size(), false);
  for (const AtomId a : task.initial_atoms) initially[a] = true;
  std::uint64_t work = 0;
  std::optional<ResourceBound> best;
  IdVector<ActionId, bool> holding(task.actions.size(), false);
  const UnaryResource* previous = nullptr;
  for (const UnaryResource& resource : resources) {
    // The resource's holders, marked for this resource only (a set's lookups per move of every
    // object were most of what was left of this bound).
    if (previous != nullptr) {
      for (const ActionId a : previous->holders) holding[a] = false;
    }
    for (const ActionId a : resource.holders) holding[a] = true;
    previous = &resource;
    std::vector<Job> jobs;
    std::set<ActionId> claimed;
    std::set<AtomId> positioned;  // goal atoms with a job as an object's position
    bool shared = false;
    for (const Target& t : targets) {
      work += t.positions.moves.size() * 2 + 1;
      if (work > budget) return best;
      Job job;
      for (const Move& m : t.positions.moves) {
        if (holding[m.action]) job.holders.insert(m.action);
      }
      // Banning every holder is banning this object's: the others are not its moves.
      if (job.holders.empty() || reachable_without(t.positions, t.goal, holding)) continue;
      for (const Move& m : t.positions.moves) {
        if (job.holders.count(m.action) == 0U) continue;
        const ground::GroundAction& action = task.action(m.action);
        const auto to_goal = t.time_to_goal.find(m.to);
        if (to_goal == t.time_to_goal.end()) continue;  // a move that cannot lead to the goal
        job.release = std::min(job.release, earliest[action.start]);
        job.processing = std::min(job.processing, durations[m.action].lower);
        // After the holder's end: the way on from where the move led, less what of it the
        // holder itself may have covered.
        job.tail = std::min(job.tail, std::max<std::int64_t>(0, to_goal->second - (durations[m.action].upper - m.delay)));
      }
      if (job.release == kNever || job.processing == kNever || job.tail == kNever) continue;
      for (const ActionId a : job.holders) shared = shared || !claimed.insert(a).second;
      jobs.push_back(std::move(job));
      positioned.insert(t.goal);
    }
    // A goal atom false at the start that only holders add (a fuse mended while the one hand is
    // busy): some holder runs for it. Its tail is 0: the makespan covers the holder's end.
    for (const ground::Literal& l : task.goal.front().literals) {
      const Writers& w = writers[l.atom];
      if (!l.positive || initially[l.atom] || w.irregular || w.adders.empty() || positioned.count(l.atom) != 0U) continue;
      Job job;
      for (const HappeningId h : w.adders) job.holders.insert(task.happening(h).action);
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
