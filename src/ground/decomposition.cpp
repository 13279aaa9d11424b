#include "dartplan/ground/decomposition.hpp"

#include <numeric>

#include "task_assembly.hpp"

namespace dartplan::ground {

namespace {

class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0U); }
  std::uint32_t find(std::uint32_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) { parent_[find(a)] = find(b); }

 private:
  std::vector<std::uint32_t> parent_;
};

}  // namespace

std::vector<TaskPart> split_independent(const GroundTask& task) {
  auto whole = [&] {
    TaskPart part{task, {}};
    for (std::size_t a = 0; a < task.actions.size(); ++a) part.actions.emplace_back(a);
    return std::vector<TaskPart>{std::move(part)};
  };
  if (task.goal.size() != 1 || !task.timed_literals.empty() || !task.fluents.empty() || task.actions.empty()) {
    return whole();
  }
  // Atoms and actions in one union-find: an action joins every atom it touches (the task's
  // indexes list every read, add and delete).
  const auto atoms = static_cast<std::uint32_t>(task.atoms.size());
  UnionFind groups(atoms + task.actions.size());
  for (std::uint32_t atom = 0; atom < atoms; ++atom) {
    for (const UsageIndex<HappeningId>* index : {&task.atom_readers, &task.atom_adders, &task.atom_deleters}) {
      for (const HappeningId h : (*index)[atom]) groups.unite(atom, atoms + task.happening(h).action.value);
    }
  }
  std::vector<std::int32_t> part_of_root(atoms + task.actions.size(), -1);
  std::vector<std::uint32_t> action_part(task.actions.size());
  std::size_t parts = 0;
  for (std::uint32_t a = 0; a < task.actions.size(); ++a) {
    std::int32_t& part = part_of_root[groups.find(atoms + a)];
    if (part < 0) part = static_cast<std::int32_t>(parts++);
    action_part[a] = static_cast<std::uint32_t>(part);
  }
  if (parts < 2) return whole();
  // Every goal literal must belong to one part: its atom is touched by that part's actions.
  std::vector<std::vector<Literal>> goals(parts);
  for (const Literal& l : task.goal.front().literals) {
    const std::int32_t part = part_of_root[groups.find(l.atom.value)];
    if (part < 0) return whole();  // an atom no action touches: the relaxation would have said
    goals[static_cast<std::size_t>(part)].push_back(l);
  }

  std::vector<TaskPart> out(parts);
  for (std::size_t p = 0; p < parts; ++p) {
    out[p].task.domain = task.domain;
    out[p].task.problem = task.problem;
    out[p].task.goal.emplace_back().literals = goals[p];
  }
  for (std::uint32_t a = 0; a < task.actions.size(); ++a) {
    out[action_part[a]].actions.emplace_back(a);
    GroundTask& part = out[action_part[a]].task;
    const GroundAction& action = task.actions[a];
    append_action(part, action, task.happening(action.start), task.happening(action.end));
  }
  for (TaskPart& piece : out) finish_with_atoms_of(piece.task, task);
  return out;
}

}  // namespace dartplan::ground
