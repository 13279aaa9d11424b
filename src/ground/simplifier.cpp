#include "dartplan/ground/simplifier.hpp"

#include <algorithm>

#include "dartplan/ground/interference.hpp"
#include "dartplan/ground/unit_durations.hpp"
#include "id_visitor.hpp"
#include "task_assembly.hpp"

namespace dartplan::ground {

namespace {

using AtomFlags = IdVector<AtomId, bool>;
using ActionFlags = IdVector<ActionId, bool>;

// Folds the literals of `c` on atoms nothing changes: false if one of them is false for ever.
bool fold(Conjunction& c, const AtomFlags& changed, const AtomFlags& initial) {
  std::vector<Literal> kept;
  for (const Literal& l : c.literals) {
    if (changed[l.atom]) {
      kept.push_back(l);
    } else if (initial[l.atom] != l.positive) {
      return false;
    }
  }
  c.literals = std::move(kept);
  // What nothing changes cannot interfere.
  std::erase_if(c.also_read, [&](AtomId a) { return !changed[a]; });
  return true;
}

template <class Visit>
void for_each_happening(const GroundTask& task, const GroundAction& action, Visit visit) {
  visit(task.happening(action.start));
  if (action.durative) visit(task.happening(action.end));
}

// The atoms some live action's effect or a timed literal changes.
AtomFlags changing_atoms(const GroundTask& task, const ActionFlags& alive) {
  AtomFlags changed(task.atoms.size(), false);
  auto mark = [&](const EffectList& e) {
    for (const AtomId a : e.adds) changed[a] = true;
    for (const AtomId a : e.deletes) changed[a] = true;
  };
  for (const ActionId a : task.actions.ids()) {
    if (!alive[a]) continue;
    for_each_happening(task, task.action(a), [&](const Happening& h) {
      mark(h.effects);
      for (const ConditionalEffect& c : h.conditional) mark(c.effects);
    });
  }
  for (const TimedInitialLiteral& til : task.timed_literals) changed[til.literal.atom] = true;
  return changed;
}

// Folds what never changes into the live actions; one with a condition false for ever dies.
// Returns how many died.
std::size_t fold_actions(GroundTask& task, ActionFlags& alive, const AtomFlags& changed, const AtomFlags& initial) {
  std::size_t died = 0;
  for (const ActionId a : task.actions.ids()) {
    if (!alive[a]) continue;
    GroundAction& action = task.actions[a];
    bool possible = fold(action.invariant, changed, initial);
    for (const HappeningId id : {action.start, action.end}) {
      Happening& h = task.happenings[id];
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
      alive[a] = false;
      ++died;
    }
  }
  return died;
}

// Drops the goal's disjuncts that need an atom false for ever, naming those atoms.
void fold_goal(GroundTask& task, const AtomFlags& changed, const AtomFlags& initial) {
  std::vector<Conjunction> goal;
  for (Conjunction& disjunct : task.goal) {
    const Conjunction before = disjunct;
    if (fold(disjunct, changed, initial)) {
      goal.push_back(std::move(disjunct));
      continue;
    }
    for (const Literal& l : before.literals) {
      if (!changed[l.atom] && initial[l.atom] != l.positive) task.unreachable_goal_atoms.push_back(task.atom(l.atom));
    }
  }
  task.goal = std::move(goal);
}

// The live actions that can matter to the goal: backwards from it, those that add an atom needed
// true or delete one needed false, or write a fluent a needed condition, duration or fluent's
// update reads (a recharge that only raises energy is what later moves need), and what their
// conditions need in turn.
ActionFlags relevant_actions(const GroundTask& task, const ActionFlags& alive) {
  AtomFlags need_true(task.atoms.size(), false);
  AtomFlags need_false(task.atoms.size(), false);
  IdVector<FluentId, bool> need_fluent(task.fluents.size(), false);
  ActionFlags relevant(task.actions.size(), false);
  std::vector<AtomId> work;
  std::vector<FluentId> fluent_work;
  auto need_expr = [&](auto& self, const GroundExpr& e) -> void {
    if (e.kind == GroundExpr::Kind::kFluent && !need_fluent[e.fluent]) {
      need_fluent[e.fluent] = true;
      fluent_work.push_back(e.fluent);
    }
    for (const GroundExpr& arg : e.args) self(self, arg);
  };
  auto need = [&](const Conjunction& c) {
    for (const Literal& l : c.literals) {
      AtomFlags& set = l.positive ? need_true : need_false;
      if (set[l.atom]) continue;
      set[l.atom] = true;
      work.push_back(l.atom);
    }
    for (const NumericCondition& n : c.numeric) {
      need_expr(need_expr, n.lhs);
      need_expr(need_expr, n.rhs);
    }
  };
  for (const Conjunction& disjunct : task.goal) need(disjunct);
  auto make_relevant = [&](HappeningId h) {
    const ActionId a = task.happening(h).action;
    if (!alive[a] || relevant[a]) return;
    relevant[a] = true;
    const GroundAction& action = task.action(a);
    need(action.invariant);
    for (const StateDuration& d : action.duration.by_state) need_expr(need_expr, d.value);
    for_each_happening(task, action, [&](const Happening& happening) {
      need(happening.condition);
      for (const ConditionalEffect& c : happening.conditional) {
        need(c.at_start);
        need(c.over_all);
        need(c.at_end);
      }
    });
  };
  while (!work.empty() || !fluent_work.empty()) {
    if (!fluent_work.empty()) {
      const FluentId fluent = fluent_work.back();
      fluent_work.pop_back();
      for (const HappeningId h : task.fluent_writers[fluent]) {
        make_relevant(h);
        // The new value is computed from what the update reads.
        auto reads_into = [&](const EffectList& effects) {
          for (const NumericEffect& n : effects.numeric) {
            if (n.fluent == fluent) need_expr(need_expr, n.value);
          }
        };
        const Happening& happening = task.happening(h);
        reads_into(happening.effects);
        for (const ConditionalEffect& c : happening.conditional) reads_into(c.effects);
      }
      continue;
    }
    const AtomId atom = work.back();
    work.pop_back();
    if (need_true[atom]) {
      for (const HappeningId h : task.atom_adders[atom]) make_relevant(h);
    }
    if (need_false[atom]) {
      for (const HappeningId h : task.atom_deleters[atom]) make_relevant(h);
    }
  }
  return relevant;
}

// The live actions, their happenings and the atoms still mentioned, as a task of their own.
GroundTask rebuild(const GroundTask& task, const ActionFlags& alive) {
  GroundTask out;
  out.domain = task.domain;
  out.problem = task.problem;
  out.fluents = task.fluents;
  out.timed_literals = task.timed_literals;
  out.goal = task.goal;
  out.unreachable_goal_atoms = task.unreachable_goal_atoms;
  out.metric = task.metric;
  for (const ActionId a : task.actions.ids()) {
    if (!alive[a]) continue;
    const GroundAction& action = task.action(a);
    append_action(out, action, task.happening(action.start), task.happening(action.end));
  }
  finish_with_atoms_of(out, task);
  return out;
}

// Kills the durative actions whose start and end touch an atom in interfering ways but that
// cannot last `epsilon` units; returns how many.
std::size_t kill_too_short(const GroundTask& task, ActionFlags& alive, std::int64_t epsilon) {
  const IdVector<ActionId, UnitDuration> durations = unit_durations(task);
  const IdVector<HappeningId, std::vector<AtomTouch>> touches = atom_touches(task);
  std::size_t killed = 0;
  for (const ActionId a : task.actions.ids()) {
    const GroundAction& action = task.action(a);
    if (!action.durative || durations[a].upper >= epsilon) continue;
    const std::vector<AtomTouch>& start = touches[action.start];
    const std::vector<AtomTouch>& end = touches[action.end];
    const bool interfere = std::any_of(start.begin(), start.end(), [&](const AtomTouch& s) {
      return std::any_of(end.begin(), end.end(),
                         [&](const AtomTouch& e) { return e.atom == s.atom && touches_interfere(s.roles, e.roles); });
    });
    if (interfere && alive[a]) {
      alive[a] = false;
      ++killed;
    }
  }
  return killed;
}

}  // namespace

GroundTask simplify(GroundTask task, SimplifyStats* stats_out, std::int64_t epsilon_units) {
  SimplifyStats stats;
  AtomFlags initial(task.atoms.size(), false);
  for (const AtomId a : task.initial_atoms) initial[a] = true;
  ActionFlags alive(task.actions.size(), true);
  if (epsilon_units > 1) stats.actions_too_short = kill_too_short(task, alive, epsilon_units);

  // Folding kills actions, which makes more atoms unchanging and fewer actions relevant: until
  // nothing changes.
  for (bool again = true; again;) {
    const AtomFlags changed = changing_atoms(task, alive);
    const std::size_t impossible = fold_actions(task, alive, changed, initial);
    stats.actions_impossible += impossible;
    fold_goal(task, changed, initial);
    const ActionFlags relevant = relevant_actions(task, alive);
    std::size_t irrelevant = 0;
    for (const ActionId a : task.actions.ids()) {
      if (alive[a] && !relevant[a]) {
        alive[a] = false;
        ++irrelevant;
      }
    }
    stats.actions_irrelevant += irrelevant;
    again = impossible + irrelevant > 0;
  }

  GroundTask out = rebuild(task, alive);
  stats.atoms_folded = task.atoms.size() - out.atoms.size();
  if (stats_out != nullptr) *stats_out = stats;
  return out;
}

}  // namespace dartplan::ground
