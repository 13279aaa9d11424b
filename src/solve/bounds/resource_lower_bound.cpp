#include "dartplan/solve/lower_bound.hpp"

#include <algorithm>
#include <cstdint>
#include <queue>
#include <set>
#include <tuple>

#include "dartplan/ground/unary_resources.hpp"
#include "dartplan/ground/unit_durations.hpp"
#include "resource_jobs.hpp"

namespace dartplan::solve {

namespace {

using ground::ActionId;
using ground::AtomId;
using ground::HappeningId;
using ground::UnaryResource;
using Writers = ground::AtomWriters;

// The one-machine bound of jobs run one at a time, an ε apart: for the jobs released no earlier
// than one job's release and with tails no shorter than another's, that release, their
// processing and gaps, and that tail. Taken by tail, longest first, the jobs released late
// enough give every such set as a prefix (ties included at the last of them; a prefix that
// splits a tie is a smaller set, whose bound is no larger): O(J²), not J³.
std::int64_t one_machine_bound(std::vector<ResourceJob> jobs, std::int64_t epsilon) {
  std::sort(jobs.begin(), jobs.end(), [](const ResourceJob& a, const ResourceJob& b) { return a.tail > b.tail; });
  std::int64_t best = 0;
  for (const ResourceJob& a : jobs) {
    std::int64_t work = 0;
    std::int64_t count = 0;
    for (const ResourceJob& j : jobs) {
      if (j.release < a.release) continue;
      work += j.processing;
      ++count;
      best = std::max(best, a.release + work + (count - 1) * epsilon + j.tail);
    }
  }
  return best;
}

}  // namespace

JobTable resource_jobs(const ground::GroundTask& task, const IdVector<HappeningId, std::int64_t>& earliest,
                       std::int64_t epsilon_units, std::uint64_t budget) {
  JobTable table;
  if (task.goal.size() != 1) return table;
  const IdVector<AtomId, Writers> writers = ground::atom_writers(task);
  table.resources = ground::unary_resources(task, writers);
  if (table.resources.empty()) return table;
  const std::vector<UnaryResource>& resources = table.resources;
  const IdVector<ActionId, ground::UnitDuration> durations = ground::unit_durations(task);
  IdVector<ActionId, std::vector<std::uint32_t>> resources_of(task.actions.size());
  for (std::uint32_t r = 0; r < resources.size(); ++r) {
    for (const ActionId a : resources[r].holders) resources_of[a].push_back(r);
  }

  // Each goal atom that is an object's position: the object's positions and its way there.
  table.targets = position_targets(task, writers, durations, epsilon_units);
  const std::vector<PositionTarget>& targets = table.targets;
  // The targets each resource may give a job: those with a holder on one way to their goal, as
  // any set of moves that cuts every way has one there (all those with a holder if there is no
  // way). Each resource's targets in increasing order.
  std::vector<std::vector<std::uint32_t>> candidates(resources.size());
  // Each action's moves, as (target, move) pairs.
  IdVector<ActionId, std::vector<std::pair<std::uint32_t, std::uint32_t>>> moves_of(task.actions.size());
  for (std::uint32_t index = 0; index < targets.size(); ++index) {
    const PositionTarget& t = targets[index];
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
  for (const PositionTarget& t : targets) most_positions = std::max(most_positions, t.positions.atoms.size());
  std::vector<bool> seen(most_positions);
  std::vector<std::uint32_t> stack;
  std::vector<std::vector<std::uint32_t>> held_moves(targets.size());  // per target, this resource's
  std::uint64_t work = 0;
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
    std::vector<ResourceJob> jobs;
    std::set<ActionId> claimed;
    std::set<AtomId> positioned;  // goal atoms with a job as an object's position
    bool shared = false;
    for (const std::uint32_t index : candidates[r]) {
      const PositionTarget& t = targets[index];
      work += t.positions.moves.size() * 2 + 1;
      if (work > budget) return table;
      if (held_moves[index].empty() || reachable_without(t.positions, t.goal, holding, seen, stack)) continue;
      ResourceJob job;
      job.target = index;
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
      ResourceJob job;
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
      if (work > budget) return table;
      if (job.release == kNever || job.processing == kNever) continue;
      for (const ActionId a : job.holders) shared = shared || !claimed.insert(a).second;
      jobs.push_back(std::move(job));
    }
    // A holder that moves two objects at once could serve two jobs: their work is not additive.
    if (shared || jobs.size() < 2) continue;
    table.machines.push_back({r, std::move(jobs)});
  }
  table.complete = true;
  return table;
}

std::optional<ResourceBound> resource_lower_bound(const ground::GroundTask& task,
                                                  const IdVector<HappeningId, std::int64_t>& earliest,
                                                  std::int64_t epsilon_units, std::uint64_t budget) {
  const JobTable table = resource_jobs(task, earliest, epsilon_units, budget);
  std::optional<ResourceBound> best;
  for (const Machine& machine : table.machines) {
    const std::int64_t bound = one_machine_bound(machine.jobs, epsilon_units);
    if (!best || bound > best->makespan) best = ResourceBound{bound, table.resources[machine.resource].atoms, machine.jobs.size()};
  }
  return best;
}


}  // namespace dartplan::solve
