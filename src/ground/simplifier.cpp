#include "dartplan/ground/simplifier.hpp"

#include <algorithm>

#include "id_visitor.hpp"
#include "task_assembly.hpp"

namespace dartplan::ground {

namespace {

// Folds the literals of `c` on atoms nothing changes: false if one of them is false for ever.
bool fold(Conjunction& c, const std::vector<bool>& changed, const std::vector<bool>& initial) {
  std::vector<Literal> kept;
  for (const Literal& l : c.literals) {
    if (changed[l.atom.index()]) {
      kept.push_back(l);
    } else if (initial[l.atom.index()] != l.positive) {
      return false;
    }
  }
  c.literals = std::move(kept);
  return true;
}

template <class Visit>
void for_each_happening(const GroundTask& task, const GroundAction& action, Visit visit) {
  visit(task.happening(action.start));
  if (action.durative) visit(task.happening(action.end));
}

}  // namespace

GroundTask simplify(const GroundTask& input, SimplifyStats* stats_out) {
  SimplifyStats stats;
  GroundTask task = input;
  std::vector<bool> initial(task.atoms.size(), false);
  for (const AtomId a : task.initial_atoms) initial[a.index()] = true;
  std::vector<bool> alive(task.actions.size(), true);

  for (bool again = true; again;) {
    again = false;
    std::vector<bool> changed(task.atoms.size(), false);
    auto mark = [&](const EffectList& e) {
      for (const AtomId a : e.adds) changed[a.index()] = true;
      for (const AtomId a : e.deletes) changed[a.index()] = true;
    };
    for (std::size_t i = 0; i < task.actions.size(); ++i) {
      if (!alive[i]) continue;
      for_each_happening(task, task.actions[i], [&](const Happening& h) {
        mark(h.effects);
        for (const ConditionalEffect& c : h.conditional) mark(c.effects);
      });
    }
    for (const TimedInitialLiteral& til : task.timed_literals) changed[til.literal.atom.index()] = true;

    // Fold what never changes; an action with a condition that is false for ever goes.
    for (std::size_t i = 0; i < task.actions.size(); ++i) {
      if (!alive[i]) continue;
      GroundAction& action = task.actions[i];
      bool possible = fold(action.invariant, changed, initial);
      for (const HappeningId id : {action.start, action.end}) {
        Happening& h = task.happenings[id.index()];
        possible = possible && fold(h.condition, changed, initial);
        std::vector<ConditionalEffect> kept;
        for (ConditionalEffect& c : h.conditional) {
          if (fold(c.at_start, changed, initial) && fold(c.over_all, changed, initial) && fold(c.at_end, changed, initial)) {
            kept.push_back(std::move(c));
          }
        }
        h.conditional = std::move(kept);
        if (!action.durative) break;
      }
      if (!possible) {
        alive[i] = false;
        ++stats.actions_impossible;
        again = true;
      }
    }
    std::vector<Conjunction> goal;
    for (Conjunction& disjunct : task.goal) {
      const Conjunction before = disjunct;
      if (fold(disjunct, changed, initial)) {
        goal.push_back(std::move(disjunct));
        continue;
      }
      for (const Literal& l : before.literals) {
        if (!changed[l.atom.index()] && initial[l.atom.index()] != l.positive) task.unreachable_goal_atoms.push_back(task.atom(l.atom));
      }
    }
    task.goal = std::move(goal);

    // Relevance, backwards from the goal.
    std::vector<bool> need_true(task.atoms.size(), false);
    std::vector<bool> need_false(task.atoms.size(), false);
    std::vector<bool> relevant(task.actions.size(), false);
    std::vector<std::uint32_t> work;
    auto need = [&](const Conjunction& c) {
      for (const Literal& l : c.literals) {
        std::vector<bool>& set = l.positive ? need_true : need_false;
        if (set[l.atom.index()]) continue;
        set[l.atom.index()] = true;
        work.push_back(l.atom.value);
      }
    };
    for (const Conjunction& disjunct : task.goal) need(disjunct);
    auto make_relevant = [&](HappeningId h) {
      const std::size_t a = task.happening(h).action.index();
      if (!alive[a] || relevant[a]) return;
      relevant[a] = true;
      const GroundAction& action = task.actions[a];
      need(action.invariant);
      for_each_happening(task, action, [&](const Happening& happening) {
        need(happening.condition);
        for (const ConditionalEffect& c : happening.conditional) {
          need(c.at_start);
          need(c.at_end);
        }
      });
    };
    while (!work.empty()) {
      const std::uint32_t atom = work.back();
      work.pop_back();
      if (need_true[atom]) {
        for (const HappeningId h : task.atom_adders[atom]) make_relevant(h);
      }
      if (need_false[atom]) {
        for (const HappeningId h : task.atom_deleters[atom]) make_relevant(h);
      }
    }
    for (std::size_t i = 0; i < task.actions.size(); ++i) {
      if (alive[i] && !relevant[i]) {
        alive[i] = false;
        ++stats.actions_irrelevant;
        again = true;
      }
    }
  }

  // Rebuild: the live actions, their happenings, the atoms still mentioned.
  GroundTask out;
  out.domain = task.domain;
  out.problem = task.problem;
  out.fluents = task.fluents;
  out.timed_literals = task.timed_literals;
  out.goal = task.goal;
  out.unreachable_goal_atoms = task.unreachable_goal_atoms;
  out.metric = task.metric;
  for (std::size_t i = 0; i < task.actions.size(); ++i) {
    if (!alive[i]) continue;
    const GroundAction& action = task.actions[i];
    append_action(out, action, task.happening(action.start), task.happening(action.end));
  }
  finish_with_atoms_of(out, task);
  stats.atoms_folded = task.atoms.size() - out.atoms.size();
  if (stats_out != nullptr) *stats_out = stats;
  return out;
}

}  // namespace dartplan::ground
