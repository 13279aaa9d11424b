#include "dartplan/ground/decomposition.hpp"

#include <numeric>

#include "id_visitor.hpp"
#include "task_index.hpp"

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
  // Atoms and actions in one union-find: an action joins every atom it touches.
  const auto atoms = static_cast<std::uint32_t>(task.atoms.size());
  UnionFind groups(atoms + task.actions.size());
  for (std::uint32_t a = 0; a < task.actions.size(); ++a) {
    GroundTask one;
    one.actions.push_back(task.actions[a]);
    one.happenings.push_back(task.happening(task.actions[a].start));
    if (task.actions[a].durative) one.happenings.push_back(task.happening(task.actions[a].end));
    IdVisitor touch{[&](AtomId& atom) { groups.unite(atom.value, atoms + a); }, [](FluentId&) {}};
    touch(one);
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
    GroundAction action = task.actions[a];
    const ActionId id{part.actions.size()};
    Happening start = task.happening(action.start);
    start.action = id;
    action.start = HappeningId{part.happenings.size()};
    part.happenings.push_back(std::move(start));
    if (action.durative) {
      Happening end = task.happening(action.end);
      end.action = id;
      action.end = HappeningId{part.happenings.size()};
      part.happenings.push_back(std::move(end));
    } else {
      action.end = action.start;
    }
    part.actions.push_back(std::move(action));
  }
  std::vector<bool> initial(atoms, false);
  for (const AtomId a : task.initial_atoms) initial[a.index()] = true;
  for (TaskPart& piece : out) {
    GroundTask& part = piece.task;
    std::vector<std::uint32_t> map(atoms, UINT32_MAX);
    IdVisitor mark{[&](AtomId& a) { map[a.index()] = 0; }, [](FluentId&) {}};
    mark(part);
    for (std::uint32_t a = 0; a < atoms; ++a) {
      if (map[a] == UINT32_MAX) continue;
      map[a] = static_cast<std::uint32_t>(part.atoms.size());
      part.atoms.push_back(task.atoms[a]);
      if (initial[a]) part.initial_atoms.push_back(AtomId{a});
    }
    IdVisitor rename{[&](AtomId& a) { a = AtomId{map[a.index()]}; }, [](FluentId&) {}};
    rename(part);
    index_task(part);
  }
  return out;
}

}  // namespace dartplan::ground
