#include "causal_encoding.hpp"

#include <algorithm>
#include <bit>
#include <optional>
#include <tuple>

namespace dartplan::encodings {

using ground::GroundAction;
using ground::Happening;

CausalEncoding::CausalEncoding(const ground::GroundTask& task, z3::context& context, z3::solver& solver,
                               const EncodingOptions& options)
    : CountedEncoding(task, context, solver, options),
      eps_(context.int_val(options.epsilon_units)), makespan_(context.int_val(0)) {
  prepare();
}

const z3::expr& CausalEncoding::time(std::uint32_t event) const {
  const Event& e = events_[event];
  const Occurrence& o = occurrences_[e.occurrence];
  return e.is_end ? o.end : o.start;
}

void CausalEncoding::prepare() {
  require_expressible(task_, /*conditional_effects_ok=*/false, "the causal encoding");
  durations_ = unit_durations(task_);
  touches_by_happening_ = atom_touches(task_);
  touchers_.resize(task_.atoms.size());
  literals_.resize(2 * task_.atoms.size());
  copies_of_.resize(task_.actions.size());
  initially_.assign(2 * task_.atoms.size(), false);
  for (std::size_t a = 0; a < task_.atoms.size(); ++a) initially_[2 * a + 1] = true;
  for (const ground::AtomId a : task_.initial_atoms) {
    initially_[2 * a.index()] = true;
    initially_[2 * a.index() + 1] = false;
  }

  // Each action's conditions, one per literal: read at start, throughout, at end, or a mix.
  conditions_.resize(task_.actions.size());
  for (std::size_t a = 0; a < task_.actions.size(); ++a) {
    const GroundAction& action = task_.actions[a];
    enum : std::uint8_t { kAtStart = 1, kOverAll = 2, kAtEnd = 4 };
    std::map<std::uint32_t, std::uint8_t> when;
    for (const ground::Literal& l : task_.happening(action.start).condition.literals) when[literal_of(l)] |= kAtStart;
    if (action.durative) {
      for (const ground::Literal& l : action.invariant.literals) when[literal_of(l)] |= kOverAll;
      for (const ground::Literal& l : task_.happening(action.end).condition.literals) when[literal_of(l)] |= kAtEnd;
    }
    for (const auto& [literal, w] : when) {
      if (w & kOverAll) {
        conditions_[a].push_back({literal, false, true, (w & kAtStart) == 0});
        continue;
      }
      // Read at start and at end but not throughout: it may be undone and redone in between.
      if (w & kAtStart) conditions_[a].push_back({literal, false, false, false});
      if (w & kAtEnd) conditions_[a].push_back({literal, true, true, true});
    }
  }

  makespan_ = new_int("makespan");
  add(makespan_ >= 0);
  goal_choices_.reserve(task_.goal.size());
  z3::expr_vector any(context_);
  for (std::size_t d = 0; d < task_.goal.size(); ++d) {
    goal_choices_.push_back(new_bool("goal_" + std::to_string(d)));
    any.push_back(goal_choices_.back());
  }
  add(any.empty() ? context_.bool_val(false) : z3::mk_or(any));
}

void CausalEncoding::add_step() {
  ++copies_;
  std::vector<std::uint32_t> all;
  for (std::uint32_t a = 0; a < task_.actions.size(); ++a) {
    const bool never = !options_.earliest.empty() && options_.earliest[task_.actions[a].end.index()] == INT64_MAX;
    if (durations_[a].usable && !never) all.push_back(a);
  }
  add_copies(all);
}

std::optional<z3::expr_vector> CausalEncoding::plan_literals(const std::vector<PlannedAction>& plan) {
  std::map<std::uint32_t, std::size_t> uses;
  for (const PlannedAction& p : plan) ++uses[p.action.value];
  for (;;) {
    std::vector<std::uint32_t> short_of_copies;
    for (const auto& [a, n] : uses) {
      if (copies_of_[a].size() < n) short_of_copies.push_back(a);
    }
    if (short_of_copies.empty()) break;
    add_copies(short_of_copies);
  }
  if (plan.empty()) return z3::expr_vector(context_);  // asked whether plans are taken at all
  // The plan as a model: its copies used at its times, every other copy unused, and each
  // condition supported by the latest producer before it (so the check only propagates).
  std::vector<std::optional<std::pair<std::int64_t, std::int64_t>>> when(occurrences_.size());  // start, end
  z3::expr_vector parts(context_);
  std::map<std::uint32_t, std::size_t> copy;
  for (const PlannedAction& p : plan) {
    const std::uint32_t o = copies_of_[p.action.value][copy[p.action.value]++];
    const std::int64_t d = task_.actions[p.action.index()].durative ? durations_[p.action.index()].lower : 0;
    when[o] = std::make_pair(p.start, p.start + d);
    // Two bounds rather than an equation, which sends Z3 4.8 into a long search on large plans.
    const z3::expr at = context_.int_val(p.start);
    parts.push_back(occurrences_[o].used && occurrences_[o].start >= at && occurrences_[o].start <= at);
  }
  for (std::size_t o = 0; o < occurrences_.size(); ++o) {
    if (!when[o]) parts.push_back(!occurrences_[o].used);
  }
  auto event_time = [&](std::int32_t producer) -> std::optional<std::int64_t> {
    if (producer == kInitially) return -1;
    const Event& e = events_[static_cast<std::uint32_t>(producer)];
    if (!when[e.occurrence]) return std::nullopt;
    return e.is_end ? when[e.occurrence]->second : when[e.occurrence]->first;
  };
  for (const Need& need : needs_) {
    std::int64_t read_at = INT64_MAX;  // a goal literal is read after everything
    if (need.occurrence >= 0) {
      const auto& w = when[static_cast<std::size_t>(need.occurrence)];
      if (!w) continue;
      read_at = need.condition->from_end ? w->second : w->first;
    } else if (task_.goal.size() != 1) {
      continue;  // which disjunct the plan reaches is not worked out here
    }
    const z3::expr* latest = nullptr;
    std::int64_t latest_time = -2;
    for (const auto& [producer, choice] : need.choices) {
      const auto t = event_time(producer);
      if (t && *t <= read_at && *t > latest_time) {
        latest_time = *t;
        latest = &choice;
      }
    }
    if (latest != nullptr) parts.push_back(*latest);
  }
  const z3::expr literal = new_bool("planned_" + std::to_string(++extensions_));
  add(z3::implies(literal, z3::mk_and(parts)));
  z3::expr_vector literals(context_);
  literals.push_back(literal);
  return literals;
}

// One more copy of each of these actions, with its conditions, and its effects offered as
// supports to every condition encoded so far.
void CausalEncoding::add_copies(const std::vector<std::uint32_t>& actions) {
  const std::size_t first_new_event = events_.size();
  const std::size_t first_new_occurrence = occurrences_.size();
  for (const std::uint32_t a : actions) add_occurrence(a);
  // Registering an event also keeps it out of the windows opened before it.
  for (std::size_t e = first_new_event; e < events_.size(); ++e) register_event(static_cast<std::uint32_t>(e));
  for (std::size_t o = first_new_occurrence; o < occurrences_.size(); ++o) {
    const Occurrence& occurrence = occurrences_[o];
    for (const ConditionTemplate& c : conditions_[occurrence.action]) {
      needs_.push_back({c.literal, static_cast<std::int32_t>(o), &c, occurrence.used, context_.bool_val(false), 0, false, {}});
    }
  }
  if (!goal_encoded_) {
    goal_encoded_ = true;
    for (std::size_t d = 0; d < task_.goal.size(); ++d) {
      for (const ground::Literal& l : task_.goal[d].literals) {
        needs_.push_back({literal_of(l), -1, nullptr, goal_choices_[d], context_.bool_val(false), 0, false, {}});
      }
    }
  }
  for (Need& need : needs_) extend_support(need);
}


void CausalEncoding::add_occurrence(std::uint32_t a) {
  const GroundAction& action = task_.actions[a];
  const UnitDuration& d = durations_[a];
  const std::string tag = std::to_string(a) + "_" + std::to_string(copies_of_[a].size());
  const z3::expr used = new_bool("u" + tag);
  const z3::expr start = new_int("s" + tag);
  z3::expr end = start;
  if (action.durative) {
    if (d.lower == d.upper) {
      end = start + context_.int_val(d.lower);
    } else {
      end = new_int("e" + tag);
      add(end - start >= context_.int_val(d.lower));
      if (d.upper < INT64_MAX / 4) add(end - start <= context_.int_val(d.upper));
    }
  }
  // Nothing happens before the relaxation allows it (this prunes bounded makespans early).
  const auto earliest = [&](ground::HappeningId h) {
    return options_.earliest.empty() ? std::int64_t{0} : options_.earliest[h.index()];
  };
  add(start >= context_.int_val(earliest(action.start)));
  if (action.durative && earliest(action.end) > earliest(action.start) + d.lower) {
    add(end >= context_.int_val(earliest(action.end)));
  }
  add(z3::implies(used, makespan_ >= end));
  if (!copies_of_[a].empty()) {
    // Copies are used in order and do not overlap: copy k starts an ε after copy k-1 ended.
    const Occurrence& previous = occurrences_[copies_of_[a].back()];
    add(z3::implies(used, previous.used && start >= previous.end + eps_));
  }
  const auto index = static_cast<std::uint32_t>(occurrences_.size());
  copies_of_[a].push_back(index);
  occurrences_.push_back({a, static_cast<std::uint32_t>(copies_of_[a].size() - 1), used, start, end});
  size_.occurrences += 1;
  events_.push_back({index, false});
  if (action.durative) {
    events_.push_back({index, true});
    if (d.lower < options_.epsilon_units) {
      // The start and the end interfere if they touch one atom in different ways.
      bool interfere = false;
      for (const AtomTouch& s : touches_by_happening_[action.start.index()]) {
        for (const AtomTouch& e : touches_by_happening_[action.end.index()]) {
          interfere = interfere || (s.atom == e.atom && !(s.roles == e.roles && std::has_single_bit(s.roles)));
        }
      }
      if (interfere) add(z3::implies(used, end - start >= eps_));
    }
  }
}

// Files the event under every atom it touches (separating it from earlier interfering touches)
// and under every literal it makes true or false.
void CausalEncoding::register_event(std::uint32_t event) {
  const Event& e = events_[event];
  const Occurrence& o = occurrences_[e.occurrence];
  const GroundAction& action = task_.actions[o.action];
  const ground::HappeningId h = e.is_end ? action.end : action.start;
  for (const AtomTouch& t : touches_by_happening_[h.index()]) {
    for (const auto& [other, roles] : touchers_[t.atom]) separate(event, other, t.roles, roles);
    touchers_[t.atom].push_back({event, t.roles});
    if ((t.roles & (kAdd | kDelete)) == 0) continue;
    // A happening that adds and deletes an atom adds it (PDDL 2.1 applies deletes first).
    const bool adds = (t.roles & kAdd) != 0;
    LiteralUse& made_true = literals_[2 * t.atom + (adds ? 0 : 1)];
    LiteralUse& made_false = literals_[2 * t.atom + (adds ? 1 : 0)];
    for (const Window& w : made_true.windows) keep_out(w, w.last_from, event);
    made_true.producers.push_back(event);
    made_false.opposers.push_back(event);
    for (const Window& w : made_false.windows) keep_out(w, w.until, event);
  }
}

// Two events touching one atom in different ways (not both only reading, only adding or only
// deleting it) are ε apart if both happen. Copies of one action are ordered already.
void CausalEncoding::separate(std::uint32_t event, std::uint32_t other, std::uint8_t roles, std::uint8_t other_roles) {
  if (roles == other_roles && std::has_single_bit(roles)) return;
  const Occurrence& a = occurrences_[events_[event].occurrence];
  const Occurrence& b = occurrences_[events_[other].occurrence];
  if (a.action == b.action) return;
  const z3::expr& ta = time(event);
  const z3::expr& tb = time(other);
  add(z3::implies(a.used && b.used, ta - tb >= eps_ || tb - ta >= eps_));
}

const CausalEncoding::Window& CausalEncoding::window(std::uint32_t literal, std::int32_t producer) {
  LiteralUse& use = literals_[literal];
  const auto it = use.window_of.find(producer);
  if (it != use.window_of.end()) return use.windows[it->second];
  const std::string tag = std::to_string(literal) + "_" + (producer == kInitially ? std::string("init") : std::to_string(producer));
  use.window_of[producer] = use.windows.size();
  use.windows.push_back({producer, new_int("until" + tag), new_int("from" + tag)});
  for (const std::uint32_t z : use.opposers) keep_out(use.windows.back(), use.windows.back().until, z);
  for (const std::uint32_t y : use.producers) keep_out(use.windows.back(), use.windows.back().last_from, y);
  return use.windows.back();
}

// `event` does not happen after the window's producer and before `bound`: an opposer before its
// `until`, another producer before its `last_from`.
void CausalEncoding::keep_out(const Window& w, const z3::expr& bound, std::uint32_t event) {
  const Occurrence& z = occurrences_[events_[event].occurrence];
  const z3::expr& tz = time(event);
  if (w.producer == kInitially) {
    add(z3::implies(z.used, tz >= bound));
    return;
  }
  const auto producer = static_cast<std::uint32_t>(w.producer);
  if (producer == event) return;
  const Occurrence& y = occurrences_[events_[producer].occurrence];
  add(z3::implies(y.used && z.used, tz <= time(producer) || tz >= bound));
}

// Can `producer` establish what `need` reads? Not an effect of its own occurrence that comes
// too late, and not a later copy of its own action.
bool CausalEncoding::may_support(const Need& need, std::uint32_t producer) const {
  if (need.occurrence < 0) return true;
  const Occurrence& mine = occurrences_[static_cast<std::size_t>(need.occurrence)];
  const Event& e = events_[producer];
  const Occurrence& theirs = occurrences_[e.occurrence];
  if (theirs.action != mine.action || theirs.copy < mine.copy) return true;
  if (theirs.copy > mine.copy) return false;
  return !e.is_end && need.condition->own_start_may_support;
}

// Adds the producers encoded since the need was last extended to its choice of support; the
// choice stays open (a later copy may support it) unless the horizon literal closes it.
void CausalEncoding::extend_support(Need& need) {
  const LiteralUse& use = literals_[need.literal];
  const bool first = need.producers_seen == 0 && !need.initial_seen;
  z3::expr_vector options(context_);
  const std::string tag = std::to_string(&need - needs_.data());
  std::optional<z3::expr> from;
  std::optional<z3::expr> until;
  if (need.occurrence >= 0) {
    const Occurrence& o = occurrences_[static_cast<std::size_t>(need.occurrence)];
    from = need.condition->from_end ? o.end : o.start;
    until = need.condition->until_end ? o.end : o.start;
  }
  auto supported_by = [&](std::int32_t producer) {
    const Window& w = window(need.literal, producer);
    const z3::expr choice = new_bool("by" + tag + "_" + std::to_string(producer));
    const z3::expr after_end = makespan_ + context_.int_val(1);
    z3::expr then = until ? *until <= w.until && *from <= w.last_from : w.until >= after_end && w.last_from >= after_end;
    if (producer != kInitially) {
      const auto p = static_cast<std::uint32_t>(producer);
      then = then && occurrences_[events_[p].occurrence].used;
      if (from) then = then && time(p) <= *from;
    }
    add(z3::implies(choice, then));
    options.push_back(choice);
    need.choices.emplace_back(producer, choice);
  };
  if (first && initially_[need.literal]) supported_by(kInitially);
  need.initial_seen = true;
  for (; need.producers_seen < use.producers.size(); ++need.producers_seen) {
    const std::uint32_t p = use.producers[need.producers_seen];
    if (may_support(need, p)) supported_by(static_cast<std::int32_t>(p));
  }
  if (!first && options.empty()) return;
  const z3::expr open = new_bool("open" + tag + "_" + std::to_string(++extensions_));
  options.push_back(open);
  add(z3::implies(first ? need.guard : need.open, z3::mk_or(options)));
  need.open = open;
}

z3::expr CausalEncoding::horizon_literal() {
  const z3::expr literal = new_bool("horizon_" + std::to_string(++extensions_));
  for (const Need& need : needs_) {
    if (!need.open.is_false()) add(z3::implies(literal, !need.open));
  }
  return literal;
}

z3::expr CausalEncoding::at_most_actions(std::size_t n) const {
  z3::expr_vector used(context_);
  for (const Occurrence& o : occurrences_) used.push_back(o.used);
  return z3::atmost(used, static_cast<unsigned>(n));
}

std::vector<ScheduledHappening> CausalEncoding::schedule(const z3::model& model) const {
  struct Timed {
    std::int64_t time;
    std::uint32_t event;
  };
  std::vector<Timed> timed;
  for (std::uint32_t e = 0; e < events_.size(); ++e) {
    if (!model.eval(occurrences_[events_[e].occurrence].used, true).is_true()) continue;
    timed.push_back({model.eval(time(e), true).get_numeral_int64(), e});
  }
  // Events are numbered start before end, copy before copy, so ties keep executions in order.
  std::sort(timed.begin(), timed.end(),
            [](const Timed& a, const Timed& b) { return std::tie(a.time, a.event) < std::tie(b.time, b.event); });
  std::vector<ScheduledHappening> out;
  for (std::size_t i = 0; i < timed.size(); ++i) {
    const Event& e = events_[timed[i].event];
    const GroundAction& action = task_.actions[occurrences_[e.occurrence].action];
    out.push_back({e.is_end ? action.end : action.start, timed[i].time, i + 1});
  }
  return out;
}

}  // namespace dartplan::encodings
