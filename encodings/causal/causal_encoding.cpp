#include "causal_encoding.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <tuple>

namespace dartplan::encodings {

using ground::ActionId;
using ground::AtomId;
using ground::GroundAction;

CausalEncoding::CausalEncoding(const ground::GroundTask& task, z3::context& context, z3::solver& solver,
                               const EncodingOptions& options)
    : CountedEncoding(task, context, solver, options), eps_(context.int_val(options.epsilon_units)),
      makespan_(context.int_val(0)), free_makespan_(context.int_val(0)), durations_(ground::unit_durations(task)),
      touches_by_happening_(ground::atom_touches(task)), fluent_touches_(ground::fluent_touches(task)),
      timed_events_(timed_literal_events(task)) {
  fluent_touchers_.resize(task_.fluents.size());
  touchers_.resize(task_.atoms.size());
  literals_.resize(2 * task_.atoms.size());
  copies_of_.resize(task_.actions.size());
  initially_.assign(2 * task_.atoms.size(), false);
  for (const AtomId a : task_.atoms.ids()) initially_[literal_of(a, false)] = true;
  for (const AtomId a : task_.initial_atoms) {
    initially_[literal_of(a, true)] = true;
    initially_[literal_of(a, false)] = false;
  }
  prepare_conditions();
  fixed_of_.resize(task_.actions.size());
  find_unary_resources();

  makespan_ = new_int("makespan");
  add(makespan_ >= 0);
  free_makespan_ = options_.fixed.empty() ? makespan_ : new_int("free_makespan");
  if (!options_.fixed.empty()) add(free_makespan_ >= 0 && makespan_ >= free_makespan_);
  goal_choices_.reserve(task_.goal.size());
  z3::expr_vector any(context_);
  for (std::size_t d = 0; d < task_.goal.size(); ++d) {
    goal_choices_.push_back(new_bool("goal_" + std::to_string(d)));
    any.push_back(goal_choices_.back());
  }
  add(any.empty() ? context_.bool_val(false) : z3::mk_or(any));
  add_fixed_executions();
  add_timed_events();
}

// The timed literals of each time as an occurrence used at that time, of one event without
// conditions. The makespan ignores them; the goal is read after the last (see extend_support).
void CausalEncoding::add_timed_events() {
  for (std::size_t i = 0; i < timed_events_.size(); ++i) {
    const std::int64_t t = timed_events_[i].time;
    const OccurrenceId id = occurrences_.next_id();
    occurrences_.push_back({ground::ActionId{}, 0, context_.bool_val(true), context_.int_val(t), context_.int_val(t),
                            std::make_pair(t, t), i, {}});
    const EventId event = events_.next_id();
    occurrences_[id].events.push_back(event);
    events_.push_back({id, false, context_.bool_val(true)});
    register_event(event);
  }
}

const std::vector<ground::AtomTouch>& CausalEncoding::touches_of(EventId event) const {
  const Event& e = events_[event];
  const Occurrence& o = occurrences_[e.occurrence];
  if (o.timed) return timed_events_[*o.timed].touches;
  const GroundAction& action = task_.action(o.action);
  return touches_by_happening_[e.is_end ? action.end : action.start];
}

const ground::EffectList& CausalEncoding::effects_of(EventId event) const {
  const Event& e = events_[event];
  const Occurrence& o = occurrences_[e.occurrence];
  if (o.timed) return timed_events_[*o.timed].effects;
  const GroundAction& action = task_.action(o.action);
  const ground::Happening& h = task_.happening(e.is_end ? action.end : action.start);
  return e.conditional != nullptr ? h.conditional[e.conditional->index].effects : h.effects;
}

// The occurrence's start, its end, and an event per conditional effect, which fires only if
// the occurrence is used.
void CausalEncoding::add_events(OccurrenceId id) {
  const ActionId a = occurrences_[id].action;
  const z3::expr used = occurrences_[id].used;
  auto push = [&](bool is_end, const z3::expr& guard, const ConditionalTemplate* conditional) {
    occurrences_[id].events.push_back(events_.next_id());
    events_.push_back({id, is_end, guard, conditional});
  };
  push(false, used, nullptr);
  if (task_.action(a).durative) push(true, used, nullptr);
  for (const ConditionalTemplate& c : conditionals_[a]) {
    const z3::expr fires = new_bool("f" + std::to_string(id.index()) + "_" + std::to_string(&c - conditionals_[a].data()));
    add(z3::implies(fires, used));
    push(c.of_end, fires, &c);
  }
}

// The occurrence's conditions, and its conditional effects' reads: a firing effect's condition
// holds, and an effect that does not fire has one literal of its condition false.
void CausalEncoding::add_needs(OccurrenceId id, bool of_fixed) {
  auto need = [&](const ConditionTemplate& c, const z3::expr& guard, bool conditional) {
    needs_.push_back({c.literal, id, &c, guard, context_.bool_val(false), 0, false, {}, std::nullopt, of_fixed, conditional});
  };
  const z3::expr used = occurrences_[id].used;
  for (const ConditionTemplate& c : conditions_[occurrences_[id].action]) need(c, used, false);
  for (const EventId e : occurrences_[id].events) {
    const ConditionalTemplate* conditional = events_[e].conditional;
    if (conditional == nullptr) continue;
    const z3::expr fires = events_[e].guard;
    for (const ConditionTemplate& c : conditional->holds) need(c, fires, true);
    z3::expr_vector failing(context_);
    for (const ConditionTemplate& c : conditional->fails) {
      const z3::expr fails = new_bool("fails" + std::to_string(needs_.size()));
      add(z3::implies(fails, used));
      need(c, fails, true);
      failing.push_back(fails);
    }
    const ground::Happening& h = task_.happening(conditional->of_end ? task_.action(occurrences_[id].action).end
                                                                      : task_.action(occurrences_[id].action).start);
    const ground::ConditionalEffect& effect = h.conditional[conditional->index];
    if (!effect.at_start.numeric.empty() || !effect.at_end.numeric.empty()) {
      const z3::expr numeric_fails = new_bool("numfails" + std::to_string(e.index()));
      add(z3::implies(numeric_fails, used));
      events_[e].numeric_fails = numeric_fails;
      failing.push_back(numeric_fails);
    }
    add(z3::implies(used && !fires, failing.empty() ? context_.bool_val(false) : z3::mk_or(failing)));
  }
}

// The fixed executions as occurrences that are used at constant times, with their events filed
// like the copies' and their conditions to be supported (by the producer that supports them in
// the fixed part, or by a free copy).
void CausalEncoding::add_fixed_executions() {
  const EventId first_event = events_.next_id();
  for (const FixedExecution& f : options_.fixed) {
    const GroundAction& action = task_.action(f.action);
    const std::int64_t end = action.durative ? f.start + f.duration : f.start;
    const OccurrenceId id = occurrences_.next_id();
    fixed_of_[f.action].push_back(id);
    occurrences_.push_back({f.action, fixed_of_[f.action].size() - 1, context_.bool_val(true), context_.int_val(f.start),
                            context_.int_val(end), std::make_pair(f.start, end), std::nullopt, {}});
    add(makespan_ >= context_.int_val(end));
    add_events(id);
  }
  for (EventId e = first_event; e.index() < events_.size(); e = EventId{e.index() + 1}) register_event(e);
  for (const OccurrenceId o : occurrences_.ids()) add_needs(o, true);
}

std::int64_t CausalEncoding::fixed_time(EventId event) const {
  const Occurrence& o = occurrence_of(event);
  return events_[event].is_end ? o.fixed->second : o.fixed->first;
}

// Of the fixed producers of a fixed condition's literal, the latest at or before its first read
// that no fixed opposer undoes before its last read (or the initial state); nullopt if none.
std::optional<CausalEncoding::Producer> CausalEncoding::fixed_support_of(const Need& need) const {
  const Occurrence& o = occurrences_[*need.occurrence];
  const std::int64_t from = need.condition->from_end ? o.fixed->second : o.fixed->first;
  const std::int64_t until = need.condition->until_end ? o.fixed->second : o.fixed->first;
  const LiteralUse& use = literals_[need.literal];
  std::optional<Producer> best;
  std::int64_t best_time = -1;
  if (initially_[need.literal]) best = Producer{};
  for (const EventId y : use.producers) {
    if (!constant(y) || !may_support(need, y)) continue;
    const std::int64_t t = fixed_time(y);
    if (t <= from && t > best_time) {
      best = Producer{y};
      best_time = t;
    }
  }
  if (!best) return std::nullopt;
  for (const EventId z : use.opposers) {
    if (constant(z) && fixed_time(z) > best_time && fixed_time(z) < until) return std::nullopt;
  }
  return best;
}

const z3::expr& CausalEncoding::time(EventId event) const {
  const Occurrence& o = occurrence_of(event);
  return events_[event].is_end ? o.end : o.start;
}

// Each action's conditions, one per literal: read at start, throughout, at end, or a mix.
void CausalEncoding::prepare_conditions() {
  conditions_.resize(task_.actions.size());
  conditionals_.resize(task_.actions.size());
  for (const ActionId a : task_.actions.ids()) {
    const GroundAction& action = task_.action(a);
    enum : std::uint8_t { kAtStart = 1, kOverAll = 2, kAtEnd = 4 };
    std::map<LiteralId, std::uint8_t> when;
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
    prepare_conditionals(a);
  }
}

// The reads of each conditional effect's condition: its at-start part at the start (before the
// start's effects), an end effect's at-end part at the end (after the start's).
void CausalEncoding::prepare_conditionals(ActionId a) {
  const GroundAction& action = task_.action(a);
  for (const bool of_end : {false, true}) {
    if (of_end && !action.durative) break;
    const ground::Happening& h = task_.happening(of_end ? action.end : action.start);
    for (std::size_t i = 0; i < h.conditional.size(); ++i) {
      ConditionalTemplate t{of_end, i, {}, {}};
      auto read = [&](const ground::Conjunction& c, bool at_end) {
        for (const ground::Literal& l : c.literals) {
          t.holds.push_back({literal_of(l), at_end, at_end, at_end});
          t.fails.push_back({literal_of(l.atom, !l.positive), at_end, at_end, at_end});
        }
      };
      read(h.conditional[i].at_start, false);
      if (of_end) read(h.conditional[i].at_end, true);
      conditionals_[a].push_back(std::move(t));
    }
  }
}

void CausalEncoding::add_step() {
  ++copies_;
  std::vector<ActionId> all;
  for (const ActionId a : task_.actions.ids()) {
    const bool never = !options_.earliest.empty() && options_.earliest[task_.action(a).end] == INT64_MAX;
    const bool free = options_.free_actions.empty() || options_.free_actions[a];
    if (durations_[a].usable && !never && free) all.push_back(a);
  }
  add_copies(all);
  if (copies_ == 1) order_interchangeable_objects();
}

// For objects o, o' next in a class: if an action naming o' is used, one naming o starts no
// later than every one naming o' (a point m between them). First copies suffice: later copies
// of an action start after its first.
void CausalEncoding::order_interchangeable_objects() {
  if (!options_.fixed.empty() || options_.interchangeable.empty()) return;
  // Each object's first copies, in one pass over the actions.
  std::map<pddl::ObjectId, std::vector<OccurrenceId>> first_copies;
  for (const auto& members : options_.interchangeable) {
    for (const pddl::ObjectId o : members) first_copies[o];
  }
  for (const ActionId a : task_.actions.ids()) {
    if (copies_of_[a].empty()) continue;
    for (const pddl::ObjectId o : task_.action(a).args) {
      const auto it = first_copies.find(o);
      if (it != first_copies.end() && (it->second.empty() || it->second.back() != copies_of_[a].front())) {
        it->second.push_back(copies_of_[a].front());
      }
    }
  }
  std::size_t pair = 0;
  for (const std::vector<pddl::ObjectId>& members : options_.interchangeable) {
    for (std::size_t i = 1; i < members.size(); ++i) {
      const std::vector<OccurrenceId>& earlier = first_copies[members[i - 1]];
      const std::vector<OccurrenceId>& later = first_copies[members[i]];
      if (later.empty()) continue;
      if (!ordered_) ordered_ = new_bool("ordered");
      const z3::expr m = new_int("first_use_" + std::to_string(pair++));
      z3::expr_vector later_used(context_);
      for (const OccurrenceId c : later) {
        add(z3::implies(*ordered_ && occurrences_[c].used, m <= occurrences_[c].start));
        later_used.push_back(occurrences_[c].used);
      }
      z3::expr_vector earlier_first(context_);
      for (const OccurrenceId c : earlier) earlier_first.push_back(occurrences_[c].used && occurrences_[c].start <= m);
      add(z3::implies(*ordered_ && z3::mk_or(later_used),
                      earlier_first.empty() ? context_.bool_val(false) : z3::mk_or(earlier_first)));
    }
  }
}

// When a need of the plan below is read (INT64_MAX: a goal literal, read after everything);
// nullopt if its occurrence is not in the plan, or it is a goal literal of a task with more
// than one goal disjunct (which one the plan reaches is not worked out here).
std::optional<std::int64_t> CausalEncoding::read_time(
    const Need& need, const IdVector<OccurrenceId, std::optional<std::pair<std::int64_t, std::int64_t>>>& when) const {
  if (!need.occurrence) {
    if (task_.goal.size() != 1) return std::nullopt;
    return INT64_MAX;
  }
  const auto& w = when[*need.occurrence];
  if (!w) return std::nullopt;
  return need.condition->from_end ? w->second : w->first;
}

z3::expr_vector CausalEncoding::plan_literals(const std::vector<PlannedAction>& plan) {
  std::map<ActionId, std::size_t> uses;
  for (const PlannedAction& p : plan) ++uses[p.action];
  for (;;) {
    std::vector<ActionId> short_of_copies;
    for (const auto& [a, n] : uses) {
      if (copies_of_[a].size() < n) short_of_copies.push_back(a);
    }
    if (short_of_copies.empty()) break;
    add_copies(short_of_copies);
  }
  // The plan as a model: its copies used at its times, every other copy unused, and each
  // condition supported by the latest producer before it (so the check only propagates).
  IdVector<OccurrenceId, std::optional<std::pair<std::int64_t, std::int64_t>>> when(occurrences_.size());  // start, end
  z3::expr_vector parts(context_);
  std::map<ActionId, std::size_t> copy;
  for (const PlannedAction& p : plan) {
    const OccurrenceId o = copies_of_[p.action][copy[p.action]++];
    const bool durative = task_.action(p.action).durative;
    when[o] = std::make_pair(p.start, p.start + (durative ? p.duration : 0));
    // Two bounds rather than an equation, which sends Z3 4.8 into a long search on large plans.
    const z3::expr at = context_.int_val(p.start);
    parts.push_back(occurrences_[o].used && occurrences_[o].start >= at && occurrences_[o].start <= at);
    // A duration the plan chose (within bounds, or read from fluents) is the plan's too.
    if (durative && !durations_[p.action].fixed()) {
      const z3::expr end = context_.int_val(p.start + p.duration);
      parts.push_back(occurrences_[o].end >= end && occurrences_[o].end <= end);
    }
  }
  for (const OccurrenceId o : occurrences_.ids()) {
    if (occurrences_[o].fixed) {
      when[o] = occurrences_[o].fixed;
    } else if (!when[o]) {
      parts.push_back(!occurrences_[o].used);
    }
  }
  auto event_time = [&](const Producer& producer) -> std::optional<std::int64_t> {
    if (!producer) return -1;
    const auto& w = when[events_[*producer].occurrence];
    if (!w) return std::nullopt;
    return events_[*producer].is_end ? w->second : w->first;
  };
  // Which conditional effects fire is left to the check (and a condition a firing effect
  // supports may then make these supports fail: the warm start is lost, nothing else).
  for (const Need& need : needs_) {
    const std::optional<std::int64_t> read_at = read_time(need, when);
    if (!read_at || need.of_conditional) continue;
    const z3::expr* latest = nullptr;
    std::int64_t latest_time = -2;
    for (const auto& [producer, choice] : need.choices) {
      if (producer && events_[*producer].conditional != nullptr) continue;
      const auto t = event_time(producer);
      if (t && *t <= *read_at && *t > latest_time) {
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
void CausalEncoding::add_copies(const std::vector<ActionId>& actions) {
  const EventId first_new_event = events_.next_id();
  const OccurrenceId first_new_occurrence = occurrences_.next_id();
  for (const ActionId a : actions) add_occurrence(a);
  // Registering an event also keeps it out of the windows opened before it.
  for (EventId e = first_new_event; e.index() < events_.size(); e = EventId{e.index() + 1}) register_event(e);
  for (OccurrenceId o = first_new_occurrence; o.index() < occurrences_.size(); o = OccurrenceId{o.index() + 1}) {
    add_needs(o, false);
  }
  if (!goal_encoded_) {
    goal_encoded_ = true;
    for (std::size_t d = 0; d < task_.goal.size(); ++d) {
      for (const ground::Literal& l : task_.goal[d].literals) {
        needs_.push_back({literal_of(l), std::nullopt, nullptr, goal_choices_[d], context_.bool_val(false), 0, false, {},
                          std::nullopt, false});
      }
    }
  }
  for (Need& need : needs_) extend_support(need);
  keep_holders_apart(first_new_occurrence);
}

// Holders of a unary resource (ground/unary_resources.hpp) run one at a time, an ε apart. The
// supports and windows imply that; saying it pairwise lets the solver order holders directly
// (8 jobs on one machine took seconds without).
void CausalEncoding::find_unary_resources() {
  holds_.resize(task_.actions.size());
  for (ground::UnaryResource& resource : ground::unary_resources(task_, ground::atom_writers(task_))) {
    if (resource.holders.size() < 2) continue;
    for (const ActionId a : resource.holders) holds_[a].push_back(unary_holders_.size());
    unary_holders_.push_back(std::move(resource.holders));
  }
}

// Each new holder against the holders of its resources before it (older occurrences, fixed ones
// included, and new ones with smaller ids).
// Not beside fixed executions (large-neighbourhood search): there the fixed part orders most
// holders already, and on 6 x 6 routes the extra pairs did not pay (seed 1: 829.8 against
// 736.1 without them, seed 3: 812.7 against 847.4; unresolved, so left out).
void CausalEncoding::keep_holders_apart(OccurrenceId first_new) {
  if (!options_.fixed.empty()) return;
  for (OccurrenceId o = first_new; o.index() < occurrences_.size(); o = OccurrenceId{o.index() + 1}) {
    const Occurrence& x = occurrences_[o];
    if (x.timed) continue;
    std::set<OccurrenceId> done;
    for (const std::size_t r : holds_[x.action]) {
      for (const ActionId other : unary_holders_[r]) {
        if (other == x.action) continue;  // copies of one action are ordered already
        for (const std::vector<OccurrenceId>* list : {&copies_of_[other], &fixed_of_[other]}) {
          for (const OccurrenceId p : *list) {
            if (!(p < o)) continue;  // each pair once, from its later occurrence
            if (!done.insert(p).second) continue;
            const Occurrence& y = occurrences_[p];
            add(z3::implies(x.used && y.used, x.end + eps_ <= y.start || y.end + eps_ <= x.start));
          }
        }
      }
    }
  }
}

void CausalEncoding::add_occurrence(ActionId a) {
  const GroundAction& action = task_.action(a);
  const ground::UnitDuration& d = durations_[a];
  const std::string tag = std::to_string(a.index()) + "_" + std::to_string(copies_of_[a].size());
  const z3::expr used = new_bool("u" + tag);
  const z3::expr start = new_int("s" + tag);
  z3::expr end = start;
  if (action.durative) {
    if (d.fixed()) {
      end = start + context_.int_val(d.lower);
    } else {
      end = new_int("e" + tag);
      add(end - start >= context_.int_val(d.lower));
      if (d.upper < ground::kUnboundedUnits) add(end - start <= context_.int_val(d.upper));
    }
  }
  // Nothing happens before the relaxation allows it (this prunes bounded makespans early).
  const auto earliest = [&](ground::HappeningId h) { return options_.earliest.empty() ? std::int64_t{0} : options_.earliest[h]; };
  add(start >= context_.int_val(earliest(action.start)));
  if (action.durative && earliest(action.end) > earliest(action.start) + d.lower) {
    add(end >= context_.int_val(earliest(action.end)));
  }
  add(z3::implies(used, makespan_ >= end));
  if (!options_.fixed.empty()) add(z3::implies(used, free_makespan_ >= end));
  // What is left to do after it (a train's way on to its goal): a bounded makespan rules out
  // late starts at once, rather than after the search has ordered everything before them.
  const auto to_end = [&](ground::HappeningId h) { return options_.to_end.empty() ? std::int64_t{0} : options_.to_end[h]; };
  if (const std::int64_t left = to_end(action.start); left > 0) add(z3::implies(used, free_makespan_ >= start + context_.int_val(left)));
  if (const std::int64_t left = to_end(action.end); action.durative && left > 0) {
    add(z3::implies(used, free_makespan_ >= end + context_.int_val(left)));
  }
  if (!copies_of_[a].empty()) {
    // Copies are used in order and do not overlap: copy k starts an ε after copy k-1 ended.
    const Occurrence& previous = occurrences_[copies_of_[a].back()];
    add(z3::implies(used, previous.used && start >= previous.end + eps_));
  }
  for (const OccurrenceId f : fixed_of_[a]) {
    // Nor do they overlap a fixed execution of the action.
    const auto [s, e] = *occurrences_[f].fixed;
    add(z3::implies(used, end + eps_ <= context_.int_val(s) || start >= context_.int_val(e) + eps_));
  }
  const OccurrenceId id = occurrences_.next_id();
  copies_of_[a].push_back(id);
  occurrences_.push_back({a, copies_of_[a].size() - 1, used, start, end, std::nullopt, std::nullopt, {}});
  size_.occurrences += 1;
  add_events(id);
  if (!action.durative || d.lower >= options_.epsilon_units) return;
  // The start and the end interfere if they touch one atom in different ways.
  bool interfere = false;
  for (const ground::AtomTouch& s : touches_by_happening_[action.start]) {
    for (const ground::AtomTouch& e : touches_by_happening_[action.end]) {
      interfere = interfere || (s.atom == e.atom && ground::touches_interfere(s.roles, e.roles));
    }
  }
  if (interfere) add(z3::implies(used, end - start >= eps_));
}

// Files the event under every atom it touches (separating it from earlier interfering touches;
// a conditional effect's touches are its happening's) and under every literal it makes true or
// false.
void CausalEncoding::register_event(EventId event) {
  const Occurrence& o = occurrence_of(event);
  if (events_[event].conditional == nullptr) {
    for (const ground::AtomTouch& t : touches_of(event)) {
      for (const auto& [other, roles] : touchers_[t.atom]) separate(event, other, t.roles, roles);
      touchers_[t.atom].push_back({event, t.roles});
    }
    if (!o.timed) {
      const GroundAction& action = task_.action(o.action);
      for (const ground::FluentTouch& t : fluent_touches_[events_[event].is_end ? action.end : action.start]) {
        for (const auto& [other, roles] : fluent_touchers_[t.fluent]) {
          if (ground::fluent_touches_interfere(t.roles, roles)) separate_events(event, other);
        }
        fluent_touchers_[t.fluent].push_back({event, t.roles});
      }
    }
  }
  const ground::EffectList& effects = effects_of(event);
  std::vector<AtomId> adds = effects.adds;
  std::sort(adds.begin(), adds.end());
  adds.erase(std::unique(adds.begin(), adds.end()), adds.end());
  std::vector<AtomId> deletes;
  // A happening that adds and deletes an atom adds it (PDDL 2.1 applies deletes first).
  for (const AtomId a : effects.deletes) {
    if (!std::binary_search(adds.begin(), adds.end(), a) && std::find(deletes.begin(), deletes.end(), a) == deletes.end()) {
      deletes.push_back(a);
    }
  }
  for (const AtomId a : adds) made(event, a, true);
  for (const AtomId a : deletes) made(event, a, false);
}

void CausalEncoding::made(EventId event, AtomId atom, bool positive) {
  LiteralUse& made_true = literals_[literal_of(atom, positive)];
  LiteralUse& made_false = literals_[literal_of(atom, !positive)];
  for (Window& w : made_true.windows) keep_out(w, Bound::kLastFrom, event);
  made_true.producers.push_back(event);
  made_false.opposers.push_back(event);
  for (Window& w : made_false.windows) keep_out(w, Bound::kUntil, event);
}

// Two events touching one atom in different ways (not both only reading, only adding or only
// deleting it) are ε apart if both happen. Copies of one action are ordered already.
void CausalEncoding::separate(EventId event, EventId other, std::uint8_t roles, std::uint8_t other_roles) {
  if (ground::touches_interfere(roles, other_roles)) separate_events(event, other);
}

void CausalEncoding::separate_events(EventId event, EventId other) {
  if (is_fixed(event) && is_fixed(other)) return;  // the fixed part is separated already
  const Occurrence& a = occurrence_of(event);
  const Occurrence& b = occurrence_of(other);
  if (same_action(a, b)) return;
  const z3::expr& ta = time(event);
  const z3::expr& tb = time(other);
  add(z3::implies(a.used && b.used, ta - tb >= eps_ || tb - ta >= eps_));
}

const CausalEncoding::Window& CausalEncoding::window(LiteralId literal, Producer producer) {
  LiteralUse& use = literals_[literal];
  const auto it = use.window_of.find(producer);
  if (it != use.window_of.end()) return use.windows[it->second];
  const std::string tag =
      std::to_string(literal.index()) + "_" + (producer ? std::to_string(producer->index()) : std::string("init"));
  use.window_of[producer] = use.windows.size();
  use.windows.push_back({producer, new_int("until" + tag), new_int("from" + tag)});
  for (const EventId z : use.opposers) keep_out(use.windows.back(), Bound::kUntil, z);
  for (const EventId y : use.producers) keep_out(use.windows.back(), Bound::kLastFrom, y);
  return use.windows.back();
}

// `event` does not happen after the window's producer and before `bound`: an opposer before its
// `until`, another producer before its `last_from`. Between fixed events that is a constant
// bound on the window, of which only the tightest is kept.
void CausalEncoding::keep_out(Window& w, Bound which, EventId event) {
  const z3::expr& bound = which == Bound::kUntil ? w.until : w.last_from;
  if (w.producer && *w.producer == event) return;
  const bool fixed_producer = !w.producer || constant(*w.producer);
  if (fixed_producer && constant(event)) {
    const std::int64_t tz = fixed_time(event);
    if (w.producer && tz <= fixed_time(*w.producer)) return;
    std::int64_t& tightest = which == Bound::kUntil ? w.fixed_until : w.fixed_from;
    if (tz >= tightest) return;
    tightest = tz;
    add(bound <= context_.int_val(tz));
    return;
  }
  const z3::expr& z = events_[event].guard;
  const z3::expr& tz = time(event);
  if (!w.producer) {
    add(z3::implies(z, tz >= bound));
    return;
  }
  add(z3::implies(events_[*w.producer].guard && z, tz <= time(*w.producer) || tz >= bound));
}

// Whether another event of the same happening (a conditional effect, or the happening itself)
// adds the atom: then deleting it leaves it true where that one happens.
z3::expr CausalEncoding::added_beside(EventId deleter, AtomId atom) const {
  z3::expr_vector adders(context_);
  const Event& d = events_[deleter];
  for (const EventId e : occurrence_of(deleter).events) {
    if (e == deleter || events_[e].is_end != d.is_end) continue;
    const std::vector<AtomId>& adds = effects_of(e).adds;
    if (std::find(adds.begin(), adds.end(), atom) != adds.end()) adders.push_back(events_[e].guard);
  }
  return adders.empty() ? context_.bool_val(false) : z3::mk_or(adders);
}

// Can `producer` establish what `need` reads? Not an effect of its own occurrence that comes
// too late, and not a later copy of its own action.
bool CausalEncoding::may_support(const Need& need, EventId producer) const {
  if (!need.occurrence) return true;
  const Occurrence& mine = occurrences_[*need.occurrence];
  const Occurrence& theirs = occurrence_of(producer);
  if (!same_action(theirs, mine) || theirs.copy < mine.copy) return true;
  if (theirs.copy > mine.copy) return false;
  return !events_[producer].is_end && need.condition->own_start_may_support;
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
  if (need.occurrence) {
    const Occurrence& o = occurrences_[*need.occurrence];
    from = need.condition->from_end ? o.end : o.start;
    until = need.condition->until_end ? o.end : o.start;
  }
  auto supported_by = [&](Producer producer) {
    const Window& w = window(need.literal, producer);
    const z3::expr choice =
        new_bool("by" + tag + "_" + (producer ? std::to_string(producer->index()) : std::string("-1")));
    // A goal literal is read after the last action and the last timed literal.
    const z3::expr after_end = makespan_ + context_.int_val(1);
    z3::expr then = until ? *until <= w.until && *from <= w.last_from : w.until >= after_end && w.last_from >= after_end;
    if (!until && !timed_events_.empty()) {
      const z3::expr after_timed = context_.int_val(timed_events_.back().time + 1);
      then = then && w.until >= after_timed && w.last_from >= after_timed;
    }
    if (producer) {
      then = then && events_[*producer].guard;
      if (from) then = then && time(*producer) <= *from;
      if (need.literal.index() % 2 == 1) then = then && !added_beside(*producer, AtomId{need.literal.index() / 2});
    }
    add(z3::implies(choice, then));
    options.push_back(choice);
    need.choices.emplace_back(producer, choice);
  };
  if (first && need.of_fixed) need.fixed_support = fixed_support_of(need);
  // A fixed condition offers, of the fixed producers, only its support in the fixed part.
  auto offered = [&](const Producer& producer) {
    if (!need.of_fixed) return true;
    const bool fixed = !producer || constant(*producer);
    return !fixed || (need.fixed_support && *need.fixed_support == producer);
  };
  if (first && initially_[need.literal] && offered(std::nullopt)) supported_by(std::nullopt);
  need.initial_seen = true;
  for (; need.producers_seen < use.producers.size(); ++need.producers_seen) {
    const EventId p = use.producers[need.producers_seen];
    if (may_support(need, p) && offered(p)) supported_by(p);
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
  if (!task_.fluents.empty()) add_numeric_constraints(literal);
  return literal;
}

// One copy of each action takes about 2.5 assertions a (condition, writer) pair — every condition
// literal of every action with each happening that adds or deletes its atom: a support to
// choose or a threat to order — encoded at about 50 k a second (measured from 8.5 k assertions
// on 3 loops x 2 trains to 263 k on 8 x 8, and IPC match-cellar and turn-and-open). With k
// copies, each condition of each copy meets the writers' k copies.
PredictedCost CausalEncoding::predicted_cost(std::size_t horizon) const {
  double pairs = 0;
  auto count = [&](const ground::Conjunction& c) {
    for (const ground::Literal& l : c.literals) {
      pairs += static_cast<double>(task_.atom_adders[l.atom].size() + task_.atom_deleters[l.atom].size());
    }
  };
  for (const GroundAction& action : task_.actions) {
    count(task_.happening(action.start).condition);
    if (action.end != action.start) count(task_.happening(action.end).condition);
    count(action.invariant);
  }
  const double copies = static_cast<double>(horizon);
  const double assertions = 2.5 * pairs * copies * copies;
  constexpr double kAssertionsPerSecond = 50'000;
  return {assertions, assertions / kAssertionsPerSecond};
}

z3::expr CausalEncoding::at_most_actions(std::size_t n) const {
  z3::expr_vector used(context_);
  for (const Occurrence& o : occurrences_) {
    if (!o.fixed) used.push_back(o.used);
  }
  return z3::atmost(used, static_cast<unsigned>(n));
}

std::vector<ScheduledHappening> CausalEncoding::schedule(const z3::model& model) const {
  struct Timed {
    std::int64_t time;
    EventId event;
  };
  std::vector<Timed> timed;
  for (const EventId e : events_.ids()) {
    if (occurrence_of(e).timed || events_[e].conditional != nullptr) continue;
    if (!model.eval(occurrence_of(e).used, true).is_true()) continue;
    timed.push_back({model.eval(time(e), true).get_numeral_int64(), e});
  }
  // Events are numbered start before end, copy before copy, so ties keep executions in order.
  std::sort(timed.begin(), timed.end(),
            [](const Timed& a, const Timed& b) { return std::tie(a.time, a.event) < std::tie(b.time, b.event); });
  std::vector<ScheduledHappening> out;
  for (std::size_t i = 0; i < timed.size(); ++i) {
    const Event& e = events_[timed[i].event];
    const GroundAction& action = task_.action(occurrences_[e.occurrence].action);
    out.push_back({e.is_end ? action.end : action.start, timed[i].time, i + 1});
  }
  return out;
}

}  // namespace dartplan::encodings
