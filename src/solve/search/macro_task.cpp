#include "macro_task.hpp"

#include <algorithm>

#include "dartplan/ground/unit_durations.hpp"

namespace dartplan::solve::search {

using ground::AtomId;
using ground::Literal;

bool holds(const State& s, const std::vector<Literal>& literals) {
  return std::all_of(literals.begin(), literals.end(), [&](const Literal& l) { return test(s, l.atom) == l.positive; });
}

bool satisfies(const State& s, const std::vector<ground::Conjunction>& goals) {
  return std::any_of(goals.begin(), goals.end(), [&](const ground::Conjunction& g) { return holds(s, g.literals); });
}

namespace {

void apply(State& s, const std::vector<AtomId>& deletes, const std::vector<AtomId>& adds) {
  for (const AtomId a : deletes) set(s, a, false);
  for (const AtomId a : adds) set(s, a, true);
}

MacroAction make_macro(const ground::GroundTask& task, ground::ActionId id) {
  const ground::GroundAction& a = task.action(id);
  MacroAction m;
  m.action = id;
  const ground::Happening& start = task.happening(a.start);
  m.before = start.condition.literals;
  m.start_adds = start.effects.adds;
  m.start_deletes = start.effects.deletes;
  if (a.durative) {
    const ground::Happening& end = task.happening(a.end);
    m.during = a.invariant.literals;
    m.during.insert(m.during.end(), end.condition.literals.begin(), end.condition.literals.end());
    m.end_adds = end.effects.adds;
    m.end_deletes = end.effects.deletes;
  }
  auto need = [&](const Literal& l, bool after_start) {
    if (!l.positive) return;
    if (after_start && std::find(m.start_adds.begin(), m.start_adds.end(), l.atom) != m.start_adds.end()) return;
    m.relaxed_needs.push_back(l.atom);
  };
  for (const Literal& l : m.before) need(l, false);
  for (const Literal& l : m.during) need(l, true);
  std::sort(m.relaxed_needs.begin(), m.relaxed_needs.end());
  m.relaxed_needs.erase(std::unique(m.relaxed_needs.begin(), m.relaxed_needs.end()), m.relaxed_needs.end());
  m.relaxed_adds = m.start_adds;
  m.relaxed_adds.insert(m.relaxed_adds.end(), m.end_adds.begin(), m.end_adds.end());
  return m;
}

}  // namespace

bool MacroTask::searchable(const ground::GroundTask& task) {
  if (!task.fluents.empty()) return false;
  for (const ground::Happening& h : task.happenings) {
    if (!h.conditional.empty() || !h.condition.numeric.empty() || !h.effects.numeric.empty()) return false;
  }
  for (const ground::GroundAction& a : task.actions) {
    if (!a.invariant.numeric.empty()) return false;
  }
  return std::all_of(task.goal.begin(), task.goal.end(), [](const ground::Conjunction& g) { return g.numeric.empty(); });
}

MacroTask::MacroTask(const ground::GroundTask& task) : MacroTask(task, [](ground::ActionId) { return true; }) {}

MacroTask::MacroTask(const ground::GroundTask& task, const std::function<bool(ground::ActionId)>& keep) : task_(task) {
  const IdVector<ground::ActionId, ground::UnitDuration> durations = ground::unit_durations(task);
  for (const ground::ActionId a : task.actions.ids()) {
    if (durations[a].usable && keep(a)) macros_.push_back(make_macro(task, a));
  }
  needed_by_.resize(task.atoms.size());
  keyed_by_.resize(task.atoms.size());
  for (const MacroId m : macros_.ids()) {
    for (const AtomId a : macros_[m].relaxed_needs) needed_by_[a].push_back(m);
    const std::vector<Literal>& before = macros_[m].before;
    const auto key = std::find_if(before.begin(), before.end(), [](const Literal& l) { return l.positive; });
    if (key == before.end()) {
      unkeyed_.push_back(m);
    } else {
      keyed_by_[key->atom].push_back(m);
    }
  }
}

State MacroTask::initial_state() const {
  State initial((task_.atoms.size() + 63) / 64, 0);
  for (const AtomId a : task_.initial_atoms) set(initial, a, true);
  return initial;
}

std::vector<MacroId> MacroTask::applicable(const State& s) const {
  std::vector<MacroId> out;
  auto consider = [&](MacroId m) {
    if (holds(s, macros_[m].before)) out.push_back(m);
  };
  for (const MacroId m : unkeyed_) consider(m);
  for (std::size_t w = 0; w < s.size(); ++w) {
    for (std::uint64_t bits = s[w]; bits != 0; bits &= bits - 1) {
      const AtomId atom{w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits))};
      if (atom.index() < keyed_by_.size()) {
        for (const MacroId m : keyed_by_[atom]) consider(m);
      }
    }
  }
  std::sort(out.begin(), out.end());  // the same order as testing every macro
  return out;
}

std::optional<State> MacroTask::successor(const State& s, MacroId m) const {
  const MacroAction& macro = macros_[m];
  State next = s;
  search::apply(next, macro.start_deletes, macro.start_adds);
  if (!holds(next, macro.during)) return std::nullopt;
  search::apply(next, macro.end_deletes, macro.end_adds);
  return next;
}

void MacroTask::apply(State& s, MacroId m) const {
  const MacroAction& macro = macros_[m];
  search::apply(s, macro.start_deletes, macro.start_adds);
  search::apply(s, macro.end_deletes, macro.end_adds);
}

bool MacroTask::reaches(const std::vector<MacroId>& plan, const std::vector<ground::Conjunction>& goals) const {
  State s = initial_state();
  for (const MacroId m : plan) {
    if (!holds(s, macros_[m].before)) return false;
    std::optional<State> next = successor(s, m);
    if (!next) return false;
    s = std::move(*next);
  }
  return satisfies(s, goals);
}

std::vector<ground::ActionId> MacroTask::without_useless_actions(std::vector<MacroId> plan) const {
  for (std::size_t i = plan.size(); i-- > 0;) {
    std::vector<MacroId> shorter = plan;
    shorter.erase(shorter.begin() + static_cast<std::ptrdiff_t>(i));
    if (reaches(shorter, task_.goal)) plan = std::move(shorter);
  }
  return actions(plan);
}

std::vector<ground::ActionId> MacroTask::actions(const std::vector<MacroId>& plan) const {
  std::vector<ground::ActionId> out;
  for (const MacroId m : plan) out.push_back(macros_[m].action);
  return out;
}

}  // namespace dartplan::solve::search
