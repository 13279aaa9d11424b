#include "step_encoding.hpp"

#include <algorithm>

namespace dartplan::encodings {

using ground::ActionId;
using ground::AtomId;
using ground::Conjunction;
using ground::GroundAction;
using ground::Happening;
using ground::HappeningId;

StepEncoding::StepEncoding(const ground::GroundTask& task, z3::context& context, z3::solver& solver,
                           const EncodingOptions& options)
    : CountedEncoding(task, context, solver, options), durations_(ground::unit_durations(task)),
      touches_by_happening_(ground::atom_touches(task)), makespan_(context.int_val(0)),
      no_touch_(context.int_val(-options.epsilon_units)) {
  State initial(task_.atoms.size(), context_.bool_val(false));
  for (const AtomId a : task_.initial_atoms) initial[a] = context_.bool_val(true);
  states_.push_back(std::move(initial));
  occurrences_.emplace_back();
  running_.assign(task_.actions.size(), context_.bool_val(false));
  started_at_.assign(task_.actions.size(), context_.int_val(0));
  ended_at_.assign(task_.actions.size(), no_touch_);
  start_condition_held_.resize(task_.actions.size());
  for (const ActionId a : task_.actions.ids()) {
    const GroundAction& action = task_.action(a);
    if (!action.durative) continue;
    start_condition_held_[a].assign(task_.happening(action.end).conditional.size(), context_.bool_val(true));
  }
  last_read_.assign(task_.atoms.size(), no_touch_);
  last_add_.assign(task_.atoms.size(), no_touch_);
  last_delete_.assign(task_.atoms.size(), no_touch_);
  makespan_ = new_int("makespan");
  add(makespan_ >= 0);
  make_timed_events();
}

void StepEncoding::make_timed_events() {
  for (TimedLiteralEvent& e : timed_literal_events(task_)) timed_events_.push_back({std::move(e), context_.bool_val(false)});
}

const std::vector<ground::AtomTouch>& StepEncoding::touches_of(const Occurrence& o) const {
  return o.event ? timed_events_[*o.event].event.touches : touches_by_happening_[o.happening];
}

z3::expr StepEncoding::any_of(const std::vector<z3::expr>& literals) const {
  z3::expr_vector parts(context_);
  for (const z3::expr& l : literals) parts.push_back(l);
  return parts.empty() ? context_.bool_val(false) : z3::mk_or(parts);
}

z3::expr StepEncoding::holds(const Conjunction& c, const State& state) const {
  z3::expr_vector parts(context_);
  for (const ground::Literal& l : c.literals) parts.push_back(l.positive ? state[l.atom] : !state[l.atom]);
  return parts.empty() ? context_.bool_val(true) : z3::mk_and(parts);
}

void StepEncoding::add_step() {
  const std::size_t k = ++steps_;
  const std::string suffix = "_" + std::to_string(k);
  const State& before = states_[k - 1];
  std::vector<Occurrence> occurrences = make_occurrences(k);
  const std::vector<Firing> firings = constrain_occurrences(occurrences, before);
  const StepTouches touches = collect_touches(occurrences);
  State after = next_state(firings, touches, before, suffix);
  carry_executions(occurrences, before, suffix);
  // Invariants hold in every state strictly inside an execution.
  for (const ActionId a : task_.actions.ids()) {
    if (running_[a].is_false() || task_.action(a).invariant.literals.empty()) continue;
    add(z3::implies(running_[a], holds(task_.action(a).invariant, after)));
  }
  exclude_within_step(k, occurrences, touches);
  for (const AtomId a : touches.touched) separate(a, touches.by_atom[a], occurrences, k);
  states_.push_back(std::move(after));
  occurrences_.push_back(std::move(occurrences));
}

// Every happening reachable within k - 1 relaxed layers.
std::vector<StepEncoding::Occurrence> StepEncoding::make_occurrences(std::size_t k) {
  const std::string suffix = "_" + std::to_string(k);
  occurrence_index_.assign(task_.happenings.size(), std::nullopt);
  std::vector<Occurrence> occurrences;
  for (const HappeningId h : task_.happenings.ids()) {
    const Happening& happening = task_.happening(h);
    if (happening.layer + 1 > k || !durations_[happening.action].usable) continue;
    occurrence_index_[h] = occurrences.size();
    occurrences.push_back({h, new_bool("x" + std::to_string(h.index()) + suffix),
                           occurrence_time(k, "t" + std::to_string(h.index()) + suffix), std::nullopt});
  }
  for (std::size_t e = 0; e < timed_events_.size(); ++e) {
    occurrences.push_back({HappeningId{}, new_bool("til" + std::to_string(e) + suffix),
                           occurrence_time(k, "ttil" + std::to_string(e) + suffix), e});
  }
  size_.occurrences += occurrences.size();
  return occurrences;
}

// Conditions, durations, no self-overlap, the makespan; returns the literal with which each
// effect list fires.
std::vector<StepEncoding::Firing> StepEncoding::constrain_occurrences(const std::vector<Occurrence>& occurrences,
                                                                     const State& before) {
  std::vector<Firing> firings;
  for (const Occurrence& o : occurrences) {
    if (o.event) {
      // A timed event: at its time, once; it does not end the plan, so the makespan ignores it.
      TimedEvent& event = timed_events_[*o.event];
      add(z3::implies(o.x, o.t == context_.int_val(event.event.time) && !event.occurred));
      const z3::expr occurred = new_bool("tild" + std::to_string(*o.event) + "_" + std::to_string(steps_));
      add(occurred == (event.occurred || o.x));
      event.occurred = occurred;
      firings.push_back({o.x, &event.event.effects});
      continue;
    }
    const Happening& happening = task_.happening(o.happening);
    const ActionId a = happening.action;
    const ground::UnitDuration& d = durations_[a];
    add(z3::implies(o.x, o.t >= 0 && makespan_ >= o.t && holds(happening.condition, before)));
    if (happening.kind == Happening::Kind::kStart) {
      // No self-overlap, in step order and in time: interfering or not, an execution starts an
      // ε after the previous one of the same action ended.
      add(z3::implies(o.x, !running_[a]));
      if (!z3::eq(ended_at_[a], no_touch_)) add(z3::implies(o.x, o.t >= ended_at_[a] + context_.int_val(options_.epsilon_units)));
    }
    if (happening.kind == Happening::Kind::kEnd) {
      const z3::expr length = o.t - started_at_[a];
      add(z3::implies(o.x, running_[a] && (d.fixed() ? length == context_.int_val(d.lower)
                                                     : length >= context_.int_val(d.lower) &&
                                                           length <= context_.int_val(d.upper))));
    }
    firings.push_back({o.x, &happening.effects});
    for (std::size_t c = 0; c < happening.conditional.size(); ++c) {
      const ground::ConditionalEffect& effect = happening.conditional[c];
      z3::expr when = o.x;
      if (happening.kind == Happening::Kind::kEnd) {
        when = when && holds(effect.at_end, before) && start_condition_held_[a][c];
      } else {
        when = when && holds(effect.at_start, before);
      }
      firings.push_back({when, &effect.effects});
    }
  }
  return firings;
}

StepEncoding::StepTouches StepEncoding::collect_touches(const std::vector<Occurrence>& occurrences) const {
  StepTouches touches;
  touches.by_atom.resize(task_.atoms.size());
  for (std::size_t i = 0; i < occurrences.size(); ++i) {
    for (const ground::AtomTouch& t : touches_of(occurrences[i])) {
      if (touches.by_atom[t.atom].empty()) touches.touched.push_back(t.atom);
      touches.by_atom[t.atom].push_back({i, t.roles});
    }
  }
  return touches;
}

// The state after the step: p' = added or (p and not deleted).
StepEncoding::State StepEncoding::next_state(const std::vector<Firing>& firings, const StepTouches& touches,
                                             const State& before, const std::string& suffix) {
  IdVector<AtomId, std::vector<z3::expr>> added(task_.atoms.size());
  IdVector<AtomId, std::vector<z3::expr>> deleted(task_.atoms.size());
  for (const Firing& f : firings) {
    for (const AtomId a : f.effects->adds) added[a].push_back(f.when);
    for (const AtomId a : f.effects->deletes) deleted[a].push_back(f.when);
  }
  State after = before;
  for (const AtomId a : touches.touched) {
    if (added[a].empty() && deleted[a].empty()) continue;
    const z3::expr next = new_bool("p" + std::to_string(a.index()) + suffix);
    add(next == (any_of(added[a]) || (before[a] && !any_of(deleted[a]))));
    after[a] = next;
  }
  return after;
}

// Executions: running after this step, when the current one started, when the last one ended,
// and whether the at-start parts of its conditional end effects held at that start.
void StepEncoding::carry_executions(const std::vector<Occurrence>& occurrences, const State& before,
                                    const std::string& suffix) {
  IdVector<ActionId, bool> seen(task_.actions.size(), false);
  auto occurrence_of = [&](HappeningId h) -> std::optional<z3::expr> {
    if (!occurrence_index_[h]) return std::nullopt;
    return occurrences[*occurrence_index_[h]].x;
  };
  auto time_of = [&](HappeningId h) { return occurrences[*occurrence_index_[h]].t; };
  for (const Occurrence& o : occurrences) {
    if (o.event) continue;
    const ActionId a = task_.happening(o.happening).action;
    const GroundAction& action = task_.action(a);
    if (!action.durative || seen[a]) continue;
    seen[a] = true;
    const std::string tag = std::to_string(a.index()) + suffix;
    const std::optional<z3::expr> starts = occurrence_of(action.start);
    const std::optional<z3::expr> ends = occurrence_of(action.end);
    const z3::expr running = new_bool("run" + tag);
    add(running == (starts.value_or(context_.bool_val(false)) || (running_[a] && !ends.value_or(context_.bool_val(false)))));
    if (starts) {
      const z3::expr start_time = new_int("start" + tag);
      // As two implications rather than an `ite`, which difference logic cannot take.
      add(z3::implies(*starts, start_time == time_of(action.start)));
      add(z3::implies(!*starts, start_time == started_at_[a]));
      started_at_[a] = start_time;
      const Happening& end = task_.happening(action.end);
      for (std::size_t c = 0; c < end.conditional.size(); ++c) {
        if (end.conditional[c].at_start.empty()) continue;
        const z3::expr held = new_bool("held" + std::to_string(a.index()) + "_" + std::to_string(c) + suffix);
        add(held == z3::ite(*starts, holds(end.conditional[c].at_start, before), start_condition_held_[a][c]));
        start_condition_held_[a][c] = held;
      }
    }
    running_[a] = running;
    if (ends) {
      const z3::expr end_time = new_int("end" + tag);
      add(z3::implies(*ends, end_time == time_of(action.end)));
      add(z3::implies(!*ends, end_time == ended_at_[a]));
      ended_at_[a] = end_time;
    }
  }
}

// Interfering occurrences at different steps are ε apart in step order: an occurrence that
// reads the atom comes ε after its latest add and delete at earlier steps, one that adds it
// after its latest read and delete, one that deletes it after its latest read and add. The
// latest touch of each kind is one variable per atom and step, bounded below by the touches.
void StepEncoding::separate(AtomId atom, const std::vector<Touch>& touches, const std::vector<Occurrence>& occurrences,
                            std::size_t k) {
  const z3::expr eps = context_.int_val(options_.epsilon_units);
  z3::expr* latest[3] = {&last_read_[atom], &last_add_[atom], &last_delete_[atom]};
  const std::uint8_t roles[3] = {ground::kRead, ground::kAdd, ground::kDelete};
  for (const Touch& t : touches) {
    const Occurrence& o = occurrences[t.occurrence];
    for (int c = 0; c < 3; ++c) {
      // A touch conflicts with earlier touches of every other kind: reads with adds and
      // deletes, adds with reads and deletes, deletes with reads and adds.
      if ((t.roles & ~roles[c]) == 0) continue;
      if (z3::eq(*latest[c], no_touch_)) continue;
      add(z3::implies(o.x, o.t >= *latest[c] + eps));
    }
  }
  for (int c = 0; c < 3; ++c) {
    const bool any = std::any_of(touches.begin(), touches.end(), [&](const Touch& t) { return (t.roles & roles[c]) != 0; });
    if (!any) continue;
    const z3::expr next =
        new_int("last" + std::to_string(c) + "_" + std::to_string(atom.index()) + "_" + std::to_string(k));
    if (!z3::eq(*latest[c], no_touch_)) add(next >= *latest[c]);
    for (const Touch& t : touches) {
      if ((t.roles & roles[c]) != 0) add(z3::implies(occurrences[t.occurrence].x, next >= occurrences[t.occurrence].t));
    }
    *latest[c] = next;
  }
}

PredictedCost StepEncoding::predicted_cost(std::size_t horizon) const {
  // The occurrences of every step (as make_occurrences makes them: happening h at the steps
  // after its relaxed layer) and their touches; the timed events at every step.
  double occurrences = 0;
  double touches = 0;
  const double steps = static_cast<double>(horizon);
  for (const ground::HappeningId h : task_.happenings.ids()) {
    const ground::Happening& happening = task_.happening(h);
    if (happening.layer >= horizon || !durations_[happening.action].usable) continue;
    const double at = steps - static_cast<double>(happening.layer);
    occurrences += at;
    touches += at * static_cast<double>(touches_by_happening_[h].size());
  }
  for (const TimedEvent& e : timed_events_) {
    occurrences += steps;
    touches += steps * static_cast<double>(e.event.touches.size());
  }
  // About one assertion an occurrence and 5.8 a touch, encoded at about 150 k a second
  // (parallel: routes 3 x 2 to 6 x 6, 111 k to 923 k assertions, IPC turn-and-open, depots,
  // elevator, match-cellar, within 20%; the sequential encoding makes some 10% fewer).
  const double assertions = occurrences + 5.8 * touches;
  constexpr double kAssertionsPerSecond = 150'000;
  return {assertions, assertions / kAssertionsPerSecond};
}

z3::expr StepEncoding::horizon_literal() {
  const z3::expr literal = new_bool("horizon_" + std::to_string(steps_));
  z3::expr_vector goal(context_);
  for (const Conjunction& disjunct : task_.goal) goal.push_back(holds(disjunct, states_.back()));
  z3::expr_vector all(context_);
  all.push_back(goal.empty() ? context_.bool_val(false) : z3::mk_or(goal));
  for (const z3::expr& running : running_) {
    if (!running.is_false()) all.push_back(!running);
  }
  for (const TimedEvent& event : timed_events_) all.push_back(event.occurred);
  add(z3::implies(literal, z3::mk_and(all)));
  return literal;
}

z3::expr StepEncoding::at_most_actions(std::size_t n) const {
  z3::expr_vector starts(context_);
  for (const std::vector<Occurrence>& step : occurrences_) {
    for (const Occurrence& o : step) {
      if (!o.event && task_.happening(o.happening).kind != Happening::Kind::kEnd) starts.push_back(o.x);
    }
  }
  return z3::atmost(starts, static_cast<unsigned>(n));
}

std::vector<ScheduledHappening> StepEncoding::schedule(const z3::model& model) const {
  std::vector<ScheduledHappening> out;
  for (std::size_t k = 1; k < occurrences_.size(); ++k) {
    for (const Occurrence& o : occurrences_[k]) {
      if (o.event || !model.eval(o.x, true).is_true()) continue;
      out.push_back({o.happening, model.eval(o.t, true).get_numeral_int64(), k});
    }
  }
  return out;
}

}  // namespace dartplan::encodings
