#include "task_assembly.hpp"

#include <optional>

#include "id_visitor.hpp"

namespace dartplan::ground {

ActionId append_action(GroundTask& task, GroundAction action, Happening start, Happening end) {
  const ActionId id = task.actions.next_id();
  start.action = id;
  action.start = task.happenings.next_id();
  task.happenings.push_back(std::move(start));
  if (action.durative) {
    end.action = id;
    action.end = task.happenings.next_id();
    task.happenings.push_back(std::move(end));
  } else {
    action.end = action.start;
  }
  task.actions.push_back(std::move(action));
  return id;
}

void finish_with_atoms_of(GroundTask& task, const GroundTask& from) {
  // By atom of `from`: its id in `task`, once known to be used there.
  IdVector<AtomId, std::optional<AtomId>> map(from.atoms.size());
  IdVisitor mark{[&](AtomId& a) { map[a] = AtomId{}; }, [](FluentId&) {}};
  mark(task);
  task.atoms.clear();
  task.initial_atoms.clear();
  for (const AtomId a : from.atoms.ids()) {
    if (!map[a]) continue;
    map[a] = task.atoms.next_id();
    task.atoms.push_back(from.atom(a));
  }
  for (const AtomId a : from.initial_atoms) {
    if (map[a]) task.initial_atoms.push_back(a);
  }
  IdVisitor rename{[&](AtomId& a) { a = *map[a]; }, [](FluentId&) {}};
  rename(task);
  index_task(task);
}

void index_task(GroundTask& task) {
  std::vector<std::pair<AtomId, HappeningId>> readers, adders, deleters;
  std::vector<std::pair<FluentId, HappeningId>> fluent_readers, fluent_writers;
  auto read_expr = [&](auto& self, const GroundExpr& e, HappeningId h) -> void {
    if (e.kind == GroundExpr::Kind::kFluent) fluent_readers.emplace_back(e.fluent, h);
    for (const GroundExpr& arg : e.args) self(self, arg, h);
  };
  auto read = [&](const Conjunction& c, HappeningId h) {
    for (const Literal& l : c.literals) readers.emplace_back(l.atom, h);
    for (const AtomId a : c.also_read) readers.emplace_back(a, h);
    for (const NumericCondition& n : c.numeric) {
      read_expr(read_expr, n.lhs, h);
      read_expr(read_expr, n.rhs, h);
    }
  };
  auto change = [&](const EffectList& e, HappeningId h) {
    for (const AtomId a : e.adds) adders.emplace_back(a, h);
    for (const AtomId a : e.deletes) deleters.emplace_back(a, h);
    for (const NumericEffect& n : e.numeric) {
      fluent_writers.emplace_back(n.fluent, h);
      read_expr(read_expr, n.value, h);
    }
  };
  for (const GroundAction& action : task.actions) {
    // The invariant is read at both ends, as the validator counts it.
    read(action.invariant, action.start);
    if (action.durative) read(action.invariant, action.end);
    for (const StateDuration& d : action.duration.by_state) read_expr(read_expr, d.value, action.start);
    for (const HappeningId h : {action.start, action.end}) {
      const Happening& happening = task.happening(h);
      read(happening.condition, h);
      change(happening.effects, h);
      for (const ConditionalEffect& c : happening.conditional) {
        read(c.at_start, h);
        read(c.over_all, h);
        read(c.at_end, h);
        if (happening.kind == Happening::Kind::kEnd) {
          read(c.at_start, action.start);
          read(c.over_all, action.start);
        }
        change(c.effects, h);
      }
      if (!action.durative) break;
    }
  }
  using AtomIndex = UsageIndex<AtomId, HappeningId>;
  using FluentIndex = UsageIndex<FluentId, HappeningId>;
  task.atom_readers = AtomIndex::build(task.atoms.size(), std::move(readers));
  task.atom_adders = AtomIndex::build(task.atoms.size(), std::move(adders));
  task.atom_deleters = AtomIndex::build(task.atoms.size(), std::move(deleters));
  task.fluent_readers = FluentIndex::build(task.fluents.size(), std::move(fluent_readers));
  task.fluent_writers = FluentIndex::build(task.fluents.size(), std::move(fluent_writers));
}

}  // namespace dartplan::ground
