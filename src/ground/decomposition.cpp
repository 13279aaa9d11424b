#include "dartplan/ground/decomposition.hpp"

#include <numeric>
#include <optional>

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
  if (task.goal.size() != 1 || !task.timed_literals.empty() || !task.fluents.empty() || task.actions.empty()) {
    return {};
  }
  // Atoms and actions in one union-find (atoms first, then actions): an action joins every atom
  // it touches (the task's indexes list every read, add and delete).
  const auto atoms = static_cast<std::uint32_t>(task.atoms.size());
  auto node = [&](ActionId a) { return static_cast<std::uint32_t>(atoms + a.index()); };
  UnionFind groups(atoms + task.actions.size());
  for (const AtomId atom : task.atoms.ids()) {
    for (const auto* index : {&task.atom_readers, &task.atom_adders, &task.atom_deleters}) {
      for (const HappeningId h : (*index)[atom]) groups.unite(packed(atom), node(task.happening(h).action));
    }
  }
  std::vector<std::optional<std::size_t>> part_of_root(atoms + task.actions.size());
  IdVector<ActionId, std::size_t> action_part(task.actions.size());
  std::size_t parts = 0;
  for (const ActionId a : task.actions.ids()) {
    std::optional<std::size_t>& part = part_of_root[groups.find(node(a))];
    if (!part) part = parts++;
    action_part[a] = *part;
  }
  if (parts < 2) return {};
  // Every goal literal must belong to one part: its atom is touched by that part's actions.
  std::vector<std::vector<Literal>> goals(parts);
  for (const Literal& l : task.goal.front().literals) {
    const std::optional<std::size_t> part = part_of_root[groups.find(packed(l.atom))];
    if (!part) return {};  // an atom no action touches: the relaxation would have said
    goals[*part].push_back(l);
  }

  std::vector<TaskPart> out(parts);
  for (std::size_t p = 0; p < parts; ++p) {
    out[p].task.domain = task.domain;
    out[p].task.problem = task.problem;
    out[p].task.goal.emplace_back().literals = goals[p];
  }
  for (const ActionId a : task.actions.ids()) {
    out[action_part[a]].actions.push_back(a);
    GroundTask& part = out[action_part[a]].task;
    const GroundAction& action = task.action(a);
    append_action(part, action, task.happening(action.start), task.happening(action.end));
  }
  for (TaskPart& piece : out) finish_with_atoms_of(piece.task, task);
  return out;
}

}  // namespace dartplan::ground
