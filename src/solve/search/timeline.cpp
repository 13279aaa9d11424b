#include "timeline.hpp"

#include <algorithm>

#include "dartplan/core/time_units.hpp"

namespace dartplan::solve::search {

using ground::AtomId;

namespace {

std::vector<std::pair<AtomId, bool>> writes_of(const ground::EffectList& effects) {
  std::vector<std::pair<AtomId, bool>> out;
  for (const AtomId a : effects.deletes) {
    if (std::find(effects.adds.begin(), effects.adds.end(), a) == effects.adds.end()) out.emplace_back(a, false);
  }
  for (const AtomId a : effects.adds) out.emplace_back(a, true);
  return out;
}

template <class T>
void insert_sorted(std::vector<T>& list, T item) {
  const auto at = std::upper_bound(list.begin(), list.end(), item, [](const T& a, const T& b) { return a.time < b.time; });
  list.insert(at, item);
}

void insert_sorted(std::vector<std::int64_t>& list, std::int64_t time) {
  list.insert(std::upper_bound(list.begin(), list.end(), time), time);
}

}  // namespace

ActionShapes::ActionShapes(const ground::GroundTask& task)
    : shapes(task.actions.size()), usable(task.actions.size(), false), touches_by_happening(ground::atom_touches(task)) {
  const IdVector<ground::ActionId, ground::UnitDuration> durations = ground::unit_durations(task);
  for (const ground::ActionId id : task.actions.ids()) {
    const ground::GroundAction& action = task.action(id);
    ActionShape& shape = shapes[id];
    usable[id] = durations[id].usable;
    shape.durative = action.durative;
    shape.duration = action.durative ? durations[id].lower : 0;
    shape.start_writes = writes_of(task.happening(action.start).effects);
    shape.start_needs = task.happening(action.start).condition.literals;
    if (!action.durative) continue;
    shape.end_writes = writes_of(task.happening(action.end).effects);
    shape.invariant = action.invariant.literals;
    shape.end_needs = task.happening(action.end).condition.literals;
  }
}

Timeline::Timeline(const ground::GroundTask& task, std::int64_t epsilon_units)
    : Timeline(task, std::make_shared<const ActionShapes>(task), epsilon_units) {}

Timeline::Timeline(const ground::GroundTask& task, std::shared_ptr<const ActionShapes> shapes, std::int64_t epsilon_units)
    : task_(task), epsilon_(epsilon_units), shapes_(std::move(shapes)), initial_(task.atoms.size(), false),
      writes_(task.atoms.size()), needs_(task.atoms.size()), touched_(task.atoms.size()), event_times_(task.atoms.size()),
      timed_writes_(task.atoms.size()), last_true_(task.atoms.size(), -1), executions_(task.actions.size()) {
  for (const AtomId a : task.initial_atoms) {
    initial_[a] = true;
    last_true_[a] = kForever;
  }
  // Timed literals are writes at fixed times, touching their atom there (the searches take
  // only literals on the unit grid).
  for (const ground::TimedInitialLiteral& til : task.timed_literals) {
    const std::int64_t at = to_units(til.time, Rounding::kNearest).value_or(kForever);
    add_write(til.literal.atom, {at, til.literal.positive});
    insert_sorted(timed_writes_[til.literal.atom], AtomWrite{at, til.literal.positive});
    add_touch(til.literal.atom, {at, til.literal.positive ? ground::kAdd : ground::kDelete});
  }
}

void Timeline::place(ground::ActionId id, std::int64_t start) {
  emit_execution(task_, shapes_->shapes[id], shapes_->touches_by_happening, id, start, *this);
}

void Timeline::add_execution(ground::ActionId id, std::int64_t start, std::int64_t end) {
  steps_.push_back({id, start, end - start});
  executions_[id].emplace_back(start, end);
  end_ = std::max(end_, end);
}

void Timeline::add_write(AtomId atom, AtomWrite write) {
  std::vector<AtomWrite>& list = writes_[atom];
  insert_sorted(list, write);
  insert_sorted(event_times_[atom], write.time);
  // The states between two writes have the earlier one's value; the last true such span ends
  // where the next write begins.
  std::int64_t last = list.back().value ? kForever : -1;
  for (std::size_t i = list.size(); i-- > 0 && last == -1;) {
    const bool before = i == 0 ? initial_[atom] : list[i - 1].value;
    if (before) last = list[i].time - 1;
  }
  last_true_[atom] = last;
}

void Timeline::add_touch(AtomId atom, AtomTouchAt touch) {
  insert_sorted(touched_[atom], touch);
  insert_sorted(event_times_[atom], touch.time);
}

void Timeline::add_need(AtomId atom, AtomNeed need) {
  needs_[atom].push_back(need);
  if (need.to < kForever) insert_sorted(event_times_[atom], need.to);
}

void Timeline::require_forever(const ground::Literal& literal) { add_need(literal.atom, {kForever, kForever, literal.positive}); }

bool Timeline::value(AtomId atom, std::int64_t x) const {
  const std::vector<AtomWrite>& list = writes_[atom];
  const auto after = std::upper_bound(list.begin(), list.end(), x, [](std::int64_t t, const AtomWrite& w) { return t < w.time; });
  if (after == list.begin()) return initial_[atom];
  // Writes at one time agree (they would interfere otherwise); the last one stands.
  return std::prev(after)->value;
}

bool Timeline::undone_by_timed_literal(AtomId atom, std::int64_t x, bool value) const {
  const std::vector<AtomWrite>& list = timed_writes_[atom];
  auto after = std::upper_bound(list.begin(), list.end(), x, [](std::int64_t t, const AtomWrite& w) { return t < w.time; });
  return std::any_of(after, list.end(), [&](const AtomWrite& w) { return w.value != value; });
}

std::vector<Debt> Timeline::debts() const {
  std::vector<Debt> out;
  for (const AtomId atom : task_.atoms.ids()) {
    for (const AtomNeed& n : needs_[atom]) {
      bool met = value(atom, n.from) == n.value;
      const std::vector<AtomWrite>& list = writes_[atom];
      auto it = std::upper_bound(list.begin(), list.end(), n.from, [](std::int64_t t, const AtomWrite& w) { return t < w.time; });
      for (; met && it != list.end() && it->time <= n.to; ++it) met = it->value == n.value;
      if (!met) out.push_back({atom, n.value, n.from});
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end(), [](const Debt& a, const Debt& b) { return a.atom == b.atom && a.value == b.value; }),
            out.end());
  return out;
}

TimedPlan Timeline::plan() const {
  TimedPlan plan;
  plan.steps = steps_;
  std::stable_sort(plan.steps.begin(), plan.steps.end(), [](const TimedStep& a, const TimedStep& b) { return a.start < b.start; });
  for (const TimedStep& s : plan.steps) plan.makespan = std::max(plan.makespan, s.start + s.duration);
  return plan;
}

}  // namespace dartplan::solve::search
