#include "task_builder.hpp"

#include "id_visitor.hpp"
#include "task_assembly.hpp"

#include <algorithm>
#include <tuple>

namespace dartplan::ground {

namespace {

template <class T>
void keep_reached(std::vector<T>& items, const std::vector<bool>& reached) {
  std::size_t kept = 0;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (!reached[i]) continue;
    if (kept != i) items[kept] = std::move(items[i]);
    ++kept;
  }
  items.resize(kept);
}

bool includes(const Conjunction& big, const Conjunction& small) {
  return small.numeric.empty() && big.numeric.empty() &&
         std::includes(big.literals.begin(), big.literals.end(), small.literals.begin(), small.literals.end());
}

// Variants of one ground action share its effects; one whose conditions include another's
// (at every time point) can never be needed.
bool subsumes(const Draft& general, const Draft& special) {
  return includes(special.start.condition, general.start.condition) &&
         includes(special.action.invariant, general.action.invariant) &&
         includes(special.end.condition, general.end.condition);
}

GroundAtom make_atom(const TupleTable& table, std::uint32_t id, std::uint32_t layer) {
  GroundAtom atom;
  atom.predicate = pddl::PredicateId{table.head(id)};
  for (const std::uint32_t o : table.args(id)) atom.args.emplace_back(o);
  atom.layer = layer;
  return atom;
}

}  // namespace

GroundTask TaskBuilder::build(const std::vector<NormalConjunction>& goal, GroundingStats& stats) {
  GroundTask task;
  task.domain = &domain_;
  task.problem = &problem_;

  // The actions a plan can use: they can finish, and they change something.
  std::vector<Draft*> kept;
  for (Draft& draft : fixpoint_.drafts()) {
    if (draft.partial) {
      stats.dropped_unfinishable += draft.incomplete ? 1 : 0;
      continue;
    }
    ++stats.instances_made;
    if (draft.action.durative && !draft.end_reached) {
      ++stats.dropped_unfinishable;
      continue;
    }
    kept.push_back(&draft);
  }
  std::sort(kept.begin(), kept.end(), [](const auto* a, const auto* b) {
    return std::tie(a->action.schema, a->action.args, a->action.variant) <
           std::tie(b->action.schema, b->action.args, b->action.variant);
  });
  std::vector<bool> redundant(kept.size(), false);
  for (std::size_t first = 0, last = 0; first < kept.size(); first = last) {
    const GroundAction& head = kept[first]->action;
    last = first + 1;
    while (last < kept.size() && kept[last]->action.schema == head.schema && kept[last]->action.args == head.args) ++last;
    for (std::size_t i = first; i < last; ++i) {
      for (std::size_t j = first; j < last && !redundant[i]; ++j) {
        // Of two variants with the same conditions, the later one goes.
        const bool same = subsumes(*kept[i], *kept[j]) && subsumes(*kept[j], *kept[i]);
        if (i != j && !redundant[j] && subsumes(*kept[j], *kept[i]) && (!same || j < i)) redundant[i] = true;
      }
    }
  }
  stats.actions_per_schema.assign(domain_.actions.size(), 0);
  for (std::size_t k = 0; k < kept.size(); ++k) {
    Draft* draft = kept[k];
    if (redundant[k]) {
      ++stats.dropped_subsumed;
      continue;
    }
    GroundAction action = std::move(draft->action);
    Happening start = std::move(draft->start);
    Happening end = std::move(draft->end);
    keep_reached(start.conditional, draft->start_conditional_reached);
    keep_reached(end.conditional, draft->end_conditional_reached);
    if (start.effects.empty() && end.effects.empty() && start.conditional.empty() && end.conditional.empty()) {
      ++stats.dropped_without_effect;
      continue;
    }
    ++stats.actions_per_schema[action.schema];
    append_action(task, std::move(action), std::move(start), std::move(end));
  }

  task.initial_atoms = fixpoint_.initial_atoms();
  for (const pddl::TimedLiteral& til : problem_.timed_literals) {
    std::vector<std::uint32_t> args;
    for (const pddl::Term& t : til.atom.args) args.push_back(t.id);
    task.timed_literals.push_back({til.time.exact(), {fixpoint_.atom(til.atom.predicate, args), til.positive}});
  }
  std::sort(task.timed_literals.begin(), task.timed_literals.end(),
            [](const auto& a, const auto& b) { return a.time < b.time; });
  ground_goal(goal, task);
  if (problem_.metric) {
    auto value = fixpoint_.expressions().ground(problem_.metric->expression, {}, std::nullopt);
    if (value.expr) task.metric = GroundMetric{problem_.metric->minimize, std::move(*value.expr)};
  }
  renumber(task);
  index_task(task);
  return task;
}

void TaskBuilder::ground_goal(const std::vector<NormalConjunction>& goal, GroundTask& task) {
  for (const NormalConjunction& disjunct : goal) {
    Conjunction out;
    bool possible = true;
    for (const NormalLiteral& literal : disjunct) {
      const std::size_t before = out.literals.size();
      if (!fixpoint_.fold(literal, {}, std::nullopt, out)) {
        possible = false;
        if (literal.kind == NormalLiteral::Kind::kAtom && literal.positive) {
          // A static atom that is false: unreachable as surely as any.
          GroundAtom atom;
          atom.predicate = literal.atom.predicate;
          for (const pddl::Term& t : literal.atom.args) atom.args.emplace_back(t.id);
          atom.layer = GroundAtom::kUnreachable;
          task.unreachable_goal_atoms.push_back(std::move(atom));
        }
        continue;
      }
      if (out.literals.size() > before && out.literals.back().positive &&
          !fixpoint_.reached(out.literals.back().atom)) {
        possible = false;
        task.unreachable_goal_atoms.push_back(
            make_atom(fixpoint_.atom_table(), packed(out.literals.back().atom), GroundAtom::kUnreachable));
      }
    }
    if (possible) task.goal.push_back(std::move(out));
  }
}

void TaskBuilder::renumber(GroundTask& task) {
  const TupleTable& table = fixpoint_.atom_table();
  std::vector<std::uint32_t> atom_map(table.size(), UINT32_MAX);
  const std::vector<GroundFluent> all_fluents = fixpoint_.expressions().fluents();
  std::vector<std::uint32_t> fluent_map(all_fluents.size(), UINT32_MAX);

  IdVisitor mark{[&](AtomId& a) { atom_map[a.index()] = 0; }, [&](FluentId& f) { fluent_map[f.index()] = 0; }};
  mark(task);
  for (std::uint32_t id = 0; id < atom_map.size(); ++id) {
    if (atom_map[id] == UINT32_MAX) continue;
    atom_map[id] = static_cast<std::uint32_t>(task.atoms.size());
    const AtomId old{id};
    task.atoms.push_back(make_atom(table, id, fixpoint_.reached(old) ? fixpoint_.layer(old) : GroundAtom::kUnreachable));
  }
  for (std::uint32_t id = 0; id < fluent_map.size(); ++id) {
    if (fluent_map[id] == UINT32_MAX) continue;
    fluent_map[id] = static_cast<std::uint32_t>(task.fluents.size());
    task.fluents.push_back(all_fluents[id]);
  }
  IdVisitor rename{[&](AtomId& a) { a = AtomId{atom_map[a.index()]}; },
                   [&](FluentId& f) { f = FluentId{fluent_map[f.index()]}; }};
  rename(task);
}

}  // namespace dartplan::ground
