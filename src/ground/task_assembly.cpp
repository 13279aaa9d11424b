#include "task_assembly.hpp"

#include "id_visitor.hpp"

namespace dartplan::ground {

ActionId append_action(GroundTask& task, GroundAction action, Happening start, Happening end) {
  const ActionId id{task.actions.size()};
  start.action = id;
  action.start = HappeningId{task.happenings.size()};
  task.happenings.push_back(std::move(start));
  if (action.durative) {
    end.action = id;
    action.end = HappeningId{task.happenings.size()};
    task.happenings.push_back(std::move(end));
  } else {
    action.end = action.start;
  }
  task.actions.push_back(std::move(action));
  return id;
}

void finish_with_atoms_of(GroundTask& task, const GroundTask& from) {
  std::vector<std::uint32_t> map(from.atoms.size(), UINT32_MAX);
  IdVisitor mark{[&](AtomId& a) { map[a.index()] = 0; }, [](FluentId&) {}};
  mark(task);
  task.atoms.clear();
  task.initial_atoms.clear();
  for (std::uint32_t a = 0; a < from.atoms.size(); ++a) {
    if (map[a] == UINT32_MAX) continue;
    map[a] = static_cast<std::uint32_t>(task.atoms.size());
    task.atoms.push_back(from.atoms[a]);
  }
  for (const AtomId a : from.initial_atoms) {
    if (map[a.index()] != UINT32_MAX) task.initial_atoms.push_back(a);
  }
  IdVisitor rename{[&](AtomId& a) { a = AtomId{map[a.index()]}; }, [](FluentId&) {}};
  rename(task);
  index_task(task);
}

void index_task(GroundTask& task) {
  using Entries = std::vector<std::pair<std::uint32_t, HappeningId>>;
  Entries readers, adders, deleters, fluent_readers, fluent_writers;
  auto read_expr = [&](auto& self, const GroundExpr& e, HappeningId h) -> void {
    if (e.kind == GroundExpr::Kind::kFluent) fluent_readers.emplace_back(e.fluent.value, h);
    for (const GroundExpr& arg : e.args) self(self, arg, h);
  };
  auto read = [&](const Conjunction& c, HappeningId h) {
    for (const Literal& l : c.literals) readers.emplace_back(l.atom.value, h);
    for (const NumericCondition& n : c.numeric) {
      read_expr(read_expr, n.lhs, h);
      read_expr(read_expr, n.rhs, h);
    }
  };
  auto change = [&](const EffectList& e, HappeningId h) {
    for (const AtomId a : e.adds) adders.emplace_back(a.value, h);
    for (const AtomId a : e.deletes) deleters.emplace_back(a.value, h);
    for (const NumericEffect& n : e.numeric) {
      fluent_writers.emplace_back(n.fluent.value, h);
      read_expr(read_expr, n.value, h);
    }
  };
  for (const GroundAction& action : task.actions) {
    // The invariant is read at both ends, as the validator counts it.
    read(action.invariant, action.start);
    if (action.durative) read(action.invariant, action.end);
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
  task.atom_readers = UsageIndex<HappeningId>::build(task.atoms.size(), std::move(readers));
  task.atom_adders = UsageIndex<HappeningId>::build(task.atoms.size(), std::move(adders));
  task.atom_deleters = UsageIndex<HappeningId>::build(task.atoms.size(), std::move(deleters));
  task.fluent_readers = UsageIndex<HappeningId>::build(task.fluents.size(), std::move(fluent_readers));
  task.fluent_writers = UsageIndex<HappeningId>::build(task.fluents.size(), std::move(fluent_writers));
}

}  // namespace dartplan::ground
