#include "step_encoding.hpp"

#include <algorithm>
#include <optional>

#include "touches.hpp"

namespace dartplan::encodings {

using ground::Conjunction;
using ground::GroundAction;
using ground::Happening;
using ground::HappeningId;

namespace {

std::int64_t units(const Rational& seconds_value, bool round_up, bool round_down) {
  const Rational scaled = seconds_value * Rational(1000);
  const std::optional<long long> v = round_up ? scaled.ceil_int() : round_down ? scaled.floor_int() : scaled.round_int();
  return v.value_or(round_up ? INT64_MAX / 4 : 0);
}

}  // namespace

std::vector<UnitDuration> unit_durations(const ground::GroundTask& task) {
  constexpr std::int64_t kUnbounded = INT64_MAX / 4;
  std::vector<UnitDuration> out(task.actions.size());
  for (std::size_t i = 0; i < task.actions.size(); ++i) {
    const ground::DurationBounds& d = task.actions[i].duration;
    if (!task.actions[i].durative) continue;
    UnitDuration& u = out[i];
    if (d.fixed()) {
      // The printed duration is within half a unit of the true one, well inside the tolerance.
      u.lower = u.upper = std::max<std::int64_t>(1, units(*d.lower, false, false));
      continue;
    }
    u.lower = d.lower ? std::max<std::int64_t>(1, units(*d.lower, true, false)) : 1;
    u.upper = d.upper ? units(*d.upper, false, true) : kUnbounded;
    u.usable = u.lower <= u.upper;
  }
  return out;
}

StepEncoding::StepEncoding(const ground::GroundTask& task, z3::context& context, z3::solver& solver,
                           const EncodingOptions& options)
    : CountedEncoding(task, context, solver, options), makespan_(context.int_val(0)),
      no_touch_(context.int_val(-options.epsilon_units)) {
  prepare();
}

void StepEncoding::prepare() {
  require_expressible(task_, /*conditional_effects_ok=*/true, "the step encodings");
  durations_ = unit_durations(task_);
  happening_layer_.resize(task_.happenings.size());
  for (std::size_t i = 0; i < task_.happenings.size(); ++i) happening_layer_[i] = task_.happenings[i].layer;
  touches_by_happening_ = atom_touches(task_);

  std::vector<z3::expr> initial(task_.atoms.size(), context_.bool_val(false));
  for (const ground::AtomId a : task_.initial_atoms) initial[a.index()] = context_.bool_val(true);
  states_.push_back(std::move(initial));
  occurrences_.emplace_back();
  running_.assign(task_.actions.size(), context_.bool_val(false));

  started_at_.assign(task_.actions.size(), context_.int_val(0));
  ended_at_.assign(task_.actions.size(), no_touch_);
  start_condition_held_.resize(task_.actions.size());
  for (std::size_t a = 0; a < task_.actions.size(); ++a) {
    if (!task_.actions[a].durative) continue;
    start_condition_held_[a].assign(task_.happening(task_.actions[a].end).conditional.size(), context_.bool_val(true));
  }
  last_read_.assign(task_.atoms.size(), no_touch_);
  last_add_.assign(task_.atoms.size(), no_touch_);
  last_delete_.assign(task_.atoms.size(), no_touch_);
  makespan_ = new_int("makespan");
  add(makespan_ >= 0);
}

z3::expr StepEncoding::any_of(const std::vector<z3::expr>& literals) const {
  z3::expr_vector parts(context_);
  for (const z3::expr& l : literals) parts.push_back(l);
  return parts.empty() ? context_.bool_val(false) : z3::mk_or(parts);
}

z3::expr StepEncoding::holds(const Conjunction& c, const std::vector<z3::expr>& state) const {
  z3::expr_vector parts(context_);
  for (const ground::Literal& l : c.literals) parts.push_back(l.positive ? state[l.atom.index()] : !state[l.atom.index()]);
  return parts.empty() ? context_.bool_val(true) : z3::mk_and(parts);
}

void StepEncoding::add_step() {
  const std::size_t k = ++steps_;
  const std::string suffix = "_" + std::to_string(k);
  const std::vector<z3::expr>& before = states_[k - 1];

  // Occurrences: every happening reachable within k - 1 relaxed layers.
  occurrence_index_.assign(task_.happenings.size(), -1);
  std::vector<Occurrence> occurrences;
  for (std::uint32_t h = 0; h < task_.happenings.size(); ++h) {
    if (happening_layer_[h] + 1 > k) continue;
    const Happening& happening = task_.happenings[h];
    if (!durations_[happening.action.index()].usable) continue;
    occurrence_index_[h] = static_cast<std::int32_t>(occurrences.size());
    occurrences.push_back({HappeningId{h}, new_bool("x" + std::to_string(h) + suffix), occurrence_time(k, HappeningId{h})});
  }
  size_.occurrences += occurrences.size();

  // Conditions, durations, the makespan; the literal with which each effect fires.
  struct Firing {
    z3::expr when;
    const ground::EffectList* effects;
  };
  std::vector<Firing> firings;
  for (const Occurrence& o : occurrences) {
    const Happening& happening = task_.happening(o.happening);
    const std::size_t a = happening.action.index();
    const UnitDuration& d = durations_[a];
    add(z3::implies(o.x, o.t >= 0 && makespan_ >= o.t && holds(happening.condition, before)));
    if (happening.kind == Happening::Kind::kStart) {
      // No self-overlap, in step order and in time: interfering or not, an execution starts an
      // ε after the previous one of the same action ended.
      add(z3::implies(o.x, !running_[a]));
      if (!z3::eq(ended_at_[a], no_touch_)) add(z3::implies(o.x, o.t >= ended_at_[a] + context_.int_val(options_.epsilon_units)));
    }
    if (happening.kind == Happening::Kind::kEnd) {
      const z3::expr length = o.t - started_at_[a];
      add(z3::implies(o.x, running_[a] && (d.lower == d.upper ? length == context_.int_val(d.lower)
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

  // Who touches which atom at this step, and the new state: p' = added or (p and not deleted).
  std::vector<std::vector<Touch>> touches(task_.atoms.size());
  std::vector<std::uint32_t> touched;
  for (std::uint32_t i = 0; i < occurrences.size(); ++i) {
    for (const AtomTouch& t : touches_by_happening_[occurrences[i].happening.index()]) {
      if (touches[t.atom].empty()) touched.push_back(t.atom);
      touches[t.atom].push_back({i, t.roles});
    }
  }
  std::vector<std::vector<z3::expr>> added(task_.atoms.size());
  std::vector<std::vector<z3::expr>> deleted(task_.atoms.size());
  for (const Firing& f : firings) {
    for (const ground::AtomId a : f.effects->adds) added[a.index()].push_back(f.when);
    for (const ground::AtomId a : f.effects->deletes) deleted[a.index()].push_back(f.when);
  }
  std::vector<z3::expr> after = before;
  for (const std::uint32_t a : touched) {
    if (added[a].empty() && deleted[a].empty()) continue;
    const z3::expr next = new_bool("p" + std::to_string(a) + suffix);
    const z3::expr add_any = any_of(added[a]);
    const z3::expr delete_any = any_of(deleted[a]);
    add(next == (add_any || (before[a] && !delete_any)));
    after[a] = next;
  }

  // Executions: running after this step, and when the current one started.
  std::vector<bool> seen(task_.actions.size(), false);
  for (const Occurrence& o : occurrences) {
    const std::size_t a = task_.happening(o.happening).action.index();
    const GroundAction& action = task_.actions[a];
    if (!action.durative || seen[a]) continue;
    seen[a] = true;
    const std::int32_t s = occurrence_index_[action.start.index()];
    const std::int32_t e = occurrence_index_[action.end.index()];
    const z3::expr starts = s >= 0 ? occurrences[static_cast<std::size_t>(s)].x : context_.bool_val(false);
    const z3::expr ends = e >= 0 ? occurrences[static_cast<std::size_t>(e)].x : context_.bool_val(false);
    const z3::expr running = new_bool("run" + std::to_string(a) + suffix);
    add(running == (starts || (running_[a] && !ends)));
    if (s >= 0) {
      const z3::expr start_time = new_int("start" + std::to_string(a) + suffix);
      // As two implications rather than an `ite`, which difference logic cannot take.
      add(z3::implies(starts, start_time == occurrences[static_cast<std::size_t>(s)].t));
      add(z3::implies(!starts, start_time == started_at_[a]));
      started_at_[a] = start_time;
      const Happening& end = task_.happening(action.end);
      for (std::size_t c = 0; c < end.conditional.size(); ++c) {
        if (end.conditional[c].at_start.empty()) continue;
        const z3::expr held = new_bool("held" + std::to_string(a) + "_" + std::to_string(c) + suffix);
        add(held == z3::ite(starts, holds(end.conditional[c].at_start, before), start_condition_held_[a][c]));
        start_condition_held_[a][c] = held;
      }
    }
    running_[a] = running;
    if (e >= 0) {
      const z3::expr end_time = new_int("end" + std::to_string(a) + suffix);
      add(z3::implies(ends, end_time == occurrences[static_cast<std::size_t>(e)].t));
      add(z3::implies(!ends, end_time == ended_at_[a]));
      ended_at_[a] = end_time;
    }
  }
  // Invariants hold in every state strictly inside an execution.
  for (std::size_t a = 0; a < task_.actions.size(); ++a) {
    if (running_[a].is_false() || task_.actions[a].invariant.literals.empty()) continue;
    add(z3::implies(running_[a], holds(task_.actions[a].invariant, after)));
  }

  exclude_within_step(k, occurrences, touched, touches);
  for (const std::uint32_t a : touched) separate(a, touches[a], occurrences, k);
  states_.push_back(std::move(after));
  occurrences_.push_back(std::move(occurrences));
}

// Interfering occurrences at different steps are ε apart in step order: an occurrence that
// reads the atom comes ε after its latest add and delete at earlier steps, one that adds it
// after its latest read and delete, one that deletes it after its latest read and add. The
// latest touch of each kind is one variable per atom and step, bounded below by the touches.
void StepEncoding::separate(std::uint32_t atom, const std::vector<Touch>& touches,
                            const std::vector<Occurrence>& occurrences, std::size_t k) {
  const z3::expr eps = context_.int_val(options_.epsilon_units);
  z3::expr* latest[3] = {&last_read_[atom], &last_add_[atom], &last_delete_[atom]};
  const std::uint8_t roles[3] = {kRead, kAdd, kDelete};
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
    bool any = false;
    for (const Touch& t : touches) any = any || (t.roles & roles[c]) != 0;
    if (!any) continue;
    const z3::expr next = new_int("last" + std::to_string(c) + "_" + std::to_string(atom) + "_" + std::to_string(k));
    if (!z3::eq(*latest[c], no_touch_)) add(next >= *latest[c]);
    for (const Touch& t : touches) {
      if ((t.roles & roles[c]) != 0) add(z3::implies(occurrences[t.occurrence].x, next >= occurrences[t.occurrence].t));
    }
    *latest[c] = next;
  }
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
  add(z3::implies(literal, z3::mk_and(all)));
  return literal;
}

z3::expr StepEncoding::at_most_actions(std::size_t n) const {
  z3::expr_vector starts(context_);
  for (const std::vector<Occurrence>& step : occurrences_) {
    for (const Occurrence& o : step) {
      if (task_.happening(o.happening).kind != Happening::Kind::kEnd) starts.push_back(o.x);
    }
  }
  return z3::atmost(starts, static_cast<unsigned>(n));
}

std::vector<ScheduledHappening> StepEncoding::schedule(const z3::model& model) const {
  std::vector<ScheduledHappening> out;
  for (std::size_t k = 1; k < occurrences_.size(); ++k) {
    for (const Occurrence& o : occurrences_[k]) {
      if (!model.eval(o.x, true).is_true()) continue;
      out.push_back({o.happening, model.eval(o.t, true).get_numeral_int64(), k});
    }
  }
  return out;
}

}  // namespace dartplan::encodings
