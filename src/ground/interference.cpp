#include "dartplan/ground/interference.hpp"

#include <algorithm>

namespace dartplan::ground {

namespace {

// Every condition a happening reads and every effect list it applies, as interference counts
// them: an action's invariant at both its start and its end, the conditions of conditional
// effects (an end's at-start conditions are read by the start too).
template <class Reads, class Changes>
void for_each_touch_of(const GroundTask& task, const GroundAction& action, Reads reads, Changes changes) {
  for (const HappeningId h : {action.start, action.end}) {
    const Happening& happening = task.happening(h);
    reads(h, happening.condition);
    reads(h, action.invariant);
    changes(h, happening.effects);
    for (const ConditionalEffect& c : happening.conditional) {
      reads(h, c.at_start);
      reads(h, c.at_end);
      if (happening.kind == Happening::Kind::kEnd) reads(action.start, c.at_start);
      changes(h, c.effects);
    }
    if (!action.durative) break;
  }
}

template <class Reads, class Changes>
void for_each_touch(const GroundTask& task, Reads reads, Changes changes) {
  for (const GroundAction& action : task.actions) for_each_touch_of(task, action, reads, changes);
}

// The list sorted by what it touches, one entry per atom or fluent with the union of roles.
template <class Touch, class Key>
void merge_roles(std::vector<Touch>& list, Key key) {
  std::sort(list.begin(), list.end(), [&](const Touch& a, const Touch& b) { return key(a) < key(b); });
  std::vector<Touch> merged;
  for (const Touch& t : list) {
    if (!merged.empty() && key(merged.back()) == key(t)) {
      merged.back().roles |= t.roles;
    } else {
      merged.push_back(t);
    }
  }
  list = std::move(merged);
}

template <class Touch, class Key>
void merge_roles(IdVector<HappeningId, std::vector<Touch>>& touches, Key key) {
  for (std::vector<Touch>& list : touches) merge_roles(list, key);
}

// Reads and changes of atoms, as `touch(happening, atom, role)`.
template <class Touch>
auto atom_reads(Touch& touch) {
  return [&touch](HappeningId h, const Conjunction& c) {
    for (const Literal& l : c.literals) touch(h, l.atom, kRead);
    for (const AtomId a : c.also_read) touch(h, a, kRead);
  };
}
template <class Touch>
auto atom_changes(Touch& touch) {
  return [&touch](HappeningId h, const EffectList& e) {
    for (const AtomId a : e.adds) touch(h, a, kAdd);
    for (const AtomId a : e.deletes) touch(h, a, kDelete);
  };
}

}  // namespace

IdVector<HappeningId, std::vector<AtomTouch>> atom_touches(const GroundTask& task) {
  IdVector<HappeningId, std::vector<AtomTouch>> touches(task.happenings.size());
  auto touch = [&](HappeningId h, AtomId a, std::uint8_t role) { touches[h].push_back({a, role}); };
  for_each_touch(task, atom_reads(touch), atom_changes(touch));
  merge_roles(touches, [](const AtomTouch& t) { return t.atom; });
  return touches;
}

ActionTouches atom_touches_of(const GroundTask& task, ActionId action) {
  const GroundAction& a = task.action(action);
  ActionTouches touches;
  auto touch = [&](HappeningId h, AtomId atom, std::uint8_t role) {
    (h == a.end && a.durative ? touches.end : touches.start).push_back({atom, role});
  };
  for_each_touch_of(task, a, atom_reads(touch), atom_changes(touch));
  merge_roles(touches.start, [](const AtomTouch& t) { return t.atom; });
  merge_roles(touches.end, [](const AtomTouch& t) { return t.atom; });
  return touches;
}

IdVector<HappeningId, std::vector<FluentTouch>> fluent_touches(const GroundTask& task) {
  IdVector<HappeningId, std::vector<FluentTouch>> touches(task.happenings.size());
  auto touch = [&](HappeningId h, FluentId f, std::uint8_t role) { touches[h].push_back({f, role}); };
  auto read_expr = [&](auto& self, HappeningId h, const GroundExpr& e) -> void {
    if (e.kind == GroundExpr::Kind::kFluent) touch(h, e.fluent, kFluentRead);
    for (const GroundExpr& arg : e.args) self(self, h, arg);
  };
  auto reads = [&](HappeningId h, const Conjunction& c) {
    for (const NumericCondition& n : c.numeric) {
      read_expr(read_expr, h, n.lhs);
      read_expr(read_expr, h, n.rhs);
    }
  };
  auto changes = [&](HappeningId h, const EffectList& e) {
    for (const NumericEffect& n : e.numeric) {
      const bool additive = n.op == pddl::AssignOp::kIncrease || n.op == pddl::AssignOp::kDecrease;
      touch(h, n.fluent, additive ? kFluentAdditive : kFluentAssign);
      read_expr(read_expr, h, n.value);
    }
  };
  for (const GroundAction& action : task.actions) {
    for (const StateDuration& d : action.duration.by_state) read_expr(read_expr, action.start, d.value);
  }
  for_each_touch(task, reads, changes);
  merge_roles(touches, [](const FluentTouch& t) { return t.fluent; });
  return touches;
}

}  // namespace dartplan::ground
