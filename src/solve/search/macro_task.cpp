#include "macro_task.hpp"

#include <algorithm>
#include <set>

#include "dartplan/core/time_units.hpp"
#include "dartplan/ground/unary_resources.hpp"
#include "dartplan/ground/unit_durations.hpp"

namespace dartplan::solve::search {

using ground::AtomId;
using ground::Literal;

bool holds(const State& s, const std::vector<Literal>& literals) {
  return std::all_of(literals.begin(), literals.end(), [&](const Literal& l) { return test(s, l.atom) == l.positive; });
}

namespace {

void apply(State& s, const std::vector<AtomId>& deletes, const std::vector<AtomId>& adds) {
  for (const AtomId a : deletes) set(s, a, false);
  for (const AtomId a : adds) set(s, a, true);
}

void mark_reads(const ground::GroundExpr& e, std::vector<bool>& read) {
  if (e.kind == ground::GroundExpr::Kind::kFluent) read[e.fluent.index()] = true;
  for (const ground::GroundExpr& arg : e.args) mark_reads(arg, read);
}

// The fluents a condition or a duration reads, those the updates of such fluents read in turn,
// and those undefined at first.
std::vector<ground::FluentId> tracked_fluents(const ground::GroundTask& task) {
  std::vector<bool> tracked(task.fluents.size(), false);
  auto conditions = [&](const ground::Conjunction& c) {
    for (const ground::NumericCondition& n : c.numeric) {
      mark_reads(n.lhs, tracked);
      mark_reads(n.rhs, tracked);
    }
  };
  ground::for_each_condition(task, conditions);
  for (const ground::GroundAction& a : task.actions) {
    for (const ground::StateDuration& d : a.duration.by_state) mark_reads(d.value, tracked);
  }
  for (const ground::FluentId f : task.fluents.ids()) {
    if (!task.fluent(f).initial) tracked[f.index()] = true;
  }
  for (bool grew = true; grew;) {
    grew = false;
    for (const ground::Happening& h : task.happenings) {
      for (const ground::NumericEffect& n : h.effects.numeric) {
        if (!tracked[n.fluent.index()]) continue;
        std::vector<bool> before = tracked;
        mark_reads(n.value, tracked);
        grew = grew || before != tracked;
      }
    }
  }
  std::vector<ground::FluentId> out;
  for (const ground::FluentId f : task.fluents.ids()) {
    if (tracked[f.index()]) out.push_back(f);
  }
  return out;
}

std::vector<ground::NumericEffect> updates_of(const ground::EffectList& effects, const std::vector<ground::FluentId>& tracked) {
  std::vector<ground::NumericEffect> out;
  for (const ground::NumericEffect& n : effects.numeric) {
    if (std::binary_search(tracked.begin(), tracked.end(), n.fluent)) out.push_back(n);
  }
  return out;
}

MacroAction make_macro(const ground::GroundTask& task, ground::ActionId id, const std::vector<ground::FluentId>& tracked) {
  const ground::GroundAction& a = task.action(id);
  MacroAction m;
  m.action = id;
  const ground::Happening& start = task.happening(a.start);
  m.before = start.condition.literals;
  m.start_adds = start.effects.adds;
  m.start_deletes = start.effects.deletes;
  m.numeric_before = start.condition.numeric;
  m.state_duration = a.duration.depends_on_state();
  m.start_updates = updates_of(start.effects, tracked);
  if (a.durative) {
    const ground::Happening& end = task.happening(a.end);
    m.during = a.invariant.literals;
    m.during.insert(m.during.end(), end.condition.literals.begin(), end.condition.literals.end());
    m.end_adds = end.effects.adds;
    m.end_deletes = end.effects.deletes;
    m.numeric_during = a.invariant.numeric;
    m.numeric_during.insert(m.numeric_during.end(), end.condition.numeric.begin(), end.condition.numeric.end());
    m.end_updates = updates_of(end.effects, tracked);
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

// How an expression moves as fluent `f` grows: kUp, kDown, both (unknown) or neither.
enum Trend : std::uint8_t { kFlat = 0, kUp = 1, kDown = 2, kEither = 3 };

Trend flip(std::uint8_t t) { return static_cast<Trend>(((t & kUp) != 0 ? kDown : 0) | ((t & kDown) != 0 ? kUp : 0)); }

Trend trend(const ground::GroundExpr& e, ground::FluentId f) {
  using Kind = ground::GroundExpr::Kind;
  switch (e.kind) {
    case Kind::kFluent: return e.fluent == f ? kUp : kFlat;
    case Kind::kConstant:
    case Kind::kDuration:
    case Kind::kTotalTime: return kFlat;
    case Kind::kNegate: return flip(trend(e.args[0], f));
    case Kind::kSubtract: return static_cast<Trend>(trend(e.args[0], f) | flip(trend(e.args[1], f)));
    case Kind::kAdd: {
      std::uint8_t t = kFlat;
      for (const ground::GroundExpr& arg : e.args) t |= trend(arg, f);
      return static_cast<Trend>(t);
    }
    case Kind::kMultiply: {
      // One factor that moves with f, the others constant: its trend, flipped by a negative
      // product. A moving factor times one whose sign is unknown: either way.
      std::optional<Trend> moving;
      bool negative = false;
      bool all_constant_otherwise = true;
      for (const ground::GroundExpr& arg : e.args) {
        const Trend t = trend(arg, f);
        if (t != kFlat) {
          if (moving) return kEither;
          moving = t;
        } else if (arg.is_constant()) {
          negative = negative != (arg.constant < Rational(0));
        } else {
          all_constant_otherwise = false;
        }
      }
      if (!moving) return kFlat;
      if (!all_constant_otherwise) return kEither;
      return negative ? flip(*moving) : *moving;
    }
    case Kind::kDivide: {
      const Trend top = trend(e.args[0], f);
      if (trend(e.args[1], f) != kFlat) return kEither;
      if (top == kFlat) return kFlat;
      if (!e.args[1].is_constant()) return kEither;
      return e.args[1].constant < Rational(0) ? flip(top) : top;
    }
  }
  return kEither;
}

// Which way an update moves its fluent.
Trend direction(const ground::NumericEffect& n) {
  if (n.op != pddl::AssignOp::kIncrease && n.op != pddl::AssignOp::kDecrease) return kEither;
  if (!n.value.is_constant()) return kEither;
  const Trend up = n.value.constant < Rational(0) ? kDown : (n.value.constant.is_zero() ? kFlat : kUp);
  return n.op == pddl::AssignOp::kIncrease ? up : flip(up);
}

// Whether `update` may move `condition` from false towards true.
bool may_help(const ground::NumericEffect& update, const ground::NumericCondition& condition) {
  const std::uint8_t gap = trend(condition.lhs, update.fluent) | flip(trend(condition.rhs, update.fluent));
  const Trend moves = direction(update);
  const std::uint8_t effect = ((gap & kUp) != 0 ? moves : 0) | ((gap & kDown) != 0 ? flip(moves) : 0);
  std::uint8_t wanted = kEither;
  if (condition.comparison == pddl::Comparison::kGreater || condition.comparison == pddl::Comparison::kGreaterEqual) wanted = kUp;
  if (condition.comparison == pddl::Comparison::kLess || condition.comparison == pddl::Comparison::kLessEqual) wanted = kDown;
  return (effect & wanted) != 0;
}

}  // namespace

bool MacroTask::searchable(const ground::GroundTask& task) {
  return std::all_of(task.happenings.begin(), task.happenings.end(),
                     [](const ground::Happening& h) { return h.conditional.empty(); });
}

MacroTaskBasis::MacroTaskBasis(const ground::GroundTask& task)
    : durations(ground::unit_durations(task)), tracked(tracked_fluents(task)), initially_true((task.atoms.size() + 63) / 64, 0) {
  for (const AtomId a : task.initial_atoms) set(initially_true, a, true);
}

MacroTask::MacroTask(const ground::GroundTask& task) : MacroTask(task, [](ground::ActionId) { return true; }) {}

MacroTask::MacroTask(const ground::GroundTask& task, const std::function<bool(ground::ActionId)>& keep)
    : MacroTask(task, std::make_shared<const MacroTaskBasis>(task), [&] {
        std::vector<ground::ActionId> kept;
        for (const ground::ActionId a : task.actions.ids()) {
          if (keep(a)) kept.push_back(a);
        }
        return kept;
      }()) {}

MacroTask::MacroTask(const ground::GroundTask& task, std::shared_ptr<const MacroTaskBasis> basis,
                     const std::vector<ground::ActionId>& actions)
    : task_(task), basis_(std::move(basis)), atom_words_((task.atoms.size() + 63) / 64) {
  for (const ground::ActionId a : actions) {
    if (basis_->durations[a].usable) macros_.push_back(make_macro(task, a, basis_->tracked));
  }
  // Each macro's numeric start conditions become facts of the relaxation.
  for (MacroAction& m : macros_) {
    for (const ground::NumericCondition& c : m.numeric_before) {
      m.relaxed_needs.emplace_back(task.atoms.size() + numeric_facts_.size());
      numeric_facts_.push_back(c);
    }
  }
  for (std::size_t k = 0; k < numeric_facts_.size(); ++k) {
    const ground::AtomId fact{task.atoms.size() + k};
    for (MacroAction& m : macros_) {
      auto helps = [&](const ground::NumericEffect& n) { return may_help(n, numeric_facts_[k]); };
      if (std::any_of(m.start_updates.begin(), m.start_updates.end(), helps) ||
          std::any_of(m.end_updates.begin(), m.end_updates.end(), helps)) {
        m.relaxed_adds.push_back(fact);
      }
    }
  }
  index_macros();
}

void MacroTask::index_macros() {
  needed_by_.assign(relaxed_facts(), {});
  keyed_by_.assign(task_.atoms.size(), {});
  keys_.assign(atom_words_, 0);
  unkeyed_.clear();
  for (const MacroId m : macros_.ids()) {
    for (const AtomId a : macros_[m].relaxed_needs) needed_by_[a].push_back(m);
  }
  // The key is a condition false in the initial state where there is one (a position: a train
  // is at one point of hundreds), else the one the fewest macros need. The first condition
  // was often one that holds almost everywhere (a segment's track-accessible): on the paper
  // suite's disrupted VL3 each call tested every rescue engine's drive on every segment, an
  // eighth of the weave.
  auto likelier_false = [&](const Literal& a, const Literal& b) {
    const bool a_true = test(basis_->initially_true, a.atom), b_true = test(basis_->initially_true, b.atom);
    if (a_true != b_true) return !a_true;
    return needed_by_[a.atom].size() < needed_by_[b.atom].size();
  };
  for (const MacroId m : macros_.ids()) {
    const std::vector<Literal>& before = macros_[m].before;
    auto key = before.end();
    for (auto l = before.begin(); l != before.end(); ++l) {
      if (l->positive && (key == before.end() || likelier_false(*l, *key))) key = l;
    }
    if (key == before.end()) {
      unkeyed_.push_back(m);
    } else {
      keyed_by_[key->atom].push_back(m);
      keys_[key->atom.index() / 64] |= std::uint64_t{1} << (key->atom.index() % 64);
    }
  }
}

MacroTask MacroTask::with_envelopes(const ground::GroundTask& task, std::int64_t epsilon_units) {
  MacroTask macros(task);
  macros.add_envelopes(epsilon_units);
  return macros;
}

void MacroTask::add_envelopes(std::int64_t epsilon_units) {
  const ground::GroundTask& task = task_;
  IdVector<ground::ActionId, std::optional<MacroId>> macro_of(task.actions.size());
  for (const MacroId m : macros_.ids()) macro_of[macros_[m].action] = m;
  auto plain = [&](ground::ActionId a) -> const MacroAction* {
    const std::optional<MacroId> m = macro_of[a];
    if (!m || macros_[*m].numeric() || !task.action(a).durative || !duration(a).fixed()) return nullptr;
    return &macros_[*m];
  };
  // Atoms held only while their adder runs are always false between whole macros, so no macro
  // gives them in the relaxation either: only inside an envelope are they there (a kiln ready
  // only while fired).
  const std::vector<AtomId> transient = ground::atoms_held_only_while_running(task);
  IdVector<AtomId, bool> is_transient(task.atoms.size(), false);
  for (const AtomId p : transient) is_transient[p] = true;
  if (transient.empty()) return;
  for (MacroAction& m : macros_) {
    std::erase_if(m.relaxed_adds, [&](AtomId a) { return a.index() < task.atoms.size() && is_transient[a]; });
  }
  const std::size_t cap = 4 * macros_.size();
  std::vector<MacroAction> envelopes;
  std::set<std::pair<ground::ActionId, ground::ActionId>> paired;
  for (const AtomId p : transient) {
    for (const ground::HappeningId adder : task.atom_adders[p]) {
      const ground::ActionId outer_id = task.happening(adder).action;
      const MacroAction* outer = plain(outer_id);
      if (outer == nullptr) continue;
      for (const ground::HappeningId reader : task.atom_readers[p]) {
        const ground::ActionId inner_id = task.happening(reader).action;
        const MacroAction* inner = plain(inner_id);
        if (inner == nullptr || inner_id == outer_id || !paired.emplace(outer_id, inner_id).second) continue;
        if (duration(inner_id).lower + 2 * epsilon_units > duration(outer_id).lower) continue;
        const std::vector<Literal>& outer_invariant = task.action(outer_id).invariant.literals;
        const std::vector<Literal>& inner_invariant = task.action(inner_id).invariant.literals;
        MacroAction e = *outer;
        e.inner = inner_id;
        e.inner_before = inner->before;
        e.inner_before.insert(e.inner_before.end(), inner_invariant.begin(), inner_invariant.end());
        e.inner_before.insert(e.inner_before.end(), outer_invariant.begin(), outer_invariant.end());
        e.inner_during = inner->during;  // its invariant and end condition
        e.inner_during.insert(e.inner_during.end(), outer_invariant.begin(), outer_invariant.end());
        e.inner_start_adds = inner->start_adds;
        e.inner_start_deletes = inner->start_deletes;
        e.inner_end_adds = inner->end_adds;
        e.inner_end_deletes = inner->end_deletes;
        // The relaxation: what any part needs that no earlier part adds; what every part adds.
        std::set<AtomId> given(outer->start_adds.begin(), outer->start_adds.end());
        std::set<AtomId> needs(outer->relaxed_needs.begin(), outer->relaxed_needs.end());
        auto need = [&](const std::vector<Literal>& literals) {
          for (const Literal& l : literals) {
            if (l.positive && given.count(l.atom) == 0) needs.insert(l.atom);
          }
        };
        need(e.inner_before);
        given.insert(inner->start_adds.begin(), inner->start_adds.end());
        need(e.inner_during);
        given.insert(inner->end_adds.begin(), inner->end_adds.end());
        need(outer->during);
        e.relaxed_needs.assign(needs.begin(), needs.end());
        e.relaxed_adds = outer->relaxed_adds;
        e.relaxed_adds.insert(e.relaxed_adds.end(), inner->relaxed_adds.begin(), inner->relaxed_adds.end());
        envelopes.push_back(std::move(e));
        if (envelopes.size() >= cap) break;
      }
      if (envelopes.size() >= cap) break;
    }
    if (envelopes.size() >= cap) break;
  }
  for (MacroAction& e : envelopes) macros_.push_back(std::move(e));
  index_macros();
}

State MacroTask::initial_state() const {
  State initial = basis_->initially_true;
  if (tracks_fluents()) initial.push_back(intern(ground::initial_fluent_values(task_)));
  return initial;
}

std::size_t MacroTask::TrackedHash::operator()(const ground::FluentValues& values) const {
  std::size_t h = 1469598103934665603ULL;
  for (const std::optional<Rational>& v : values) h = (h ^ (v ? v->hash() : 0x9e3779b97f4a7c15ULL)) * 1099511628211ULL;
  return h;
}

std::uint64_t MacroTask::intern(ground::FluentValues values) const {
  ground::FluentValues key;
  key.reserve(basis_->tracked.size());
  for (const ground::FluentId f : basis_->tracked) key.push_back(values[f.index()]);
  const auto [it, fresh] = valuation_index_.emplace(std::move(key), valuations_.size());
  if (fresh) valuations_.push_back(std::move(values));
  return it->second;
}

const std::vector<AtomId>& MacroTask::numeric_facts_holding(const State& s) const {
  static const std::vector<AtomId> kNone;
  if (numeric_facts_.empty()) return kNone;
  const std::uint64_t valuation = s.back();
  if (facts_holding_.size() <= valuation) facts_holding_.resize(valuations_.size());
  std::optional<std::vector<AtomId>>& facts = facts_holding_[valuation];
  if (!facts) {
    facts.emplace();
    for (std::size_t k = 0; k < numeric_facts_.size(); ++k) {
      if (ground::holds({numeric_facts_[k]}, valuations_[valuation])) facts->emplace_back(task_.atoms.size() + k);
    }
  }
  return *facts;
}

bool MacroTask::satisfies(const State& s, const std::vector<ground::Conjunction>& goals) const {
  return std::any_of(goals.begin(), goals.end(), [&](const ground::Conjunction& g) {
    return holds(s, g.literals) && (g.numeric.empty() || ground::holds(g.numeric, values(s)));
  });
}

std::vector<MacroId> MacroTask::applicable(const State& s) const {
  std::vector<MacroId> out;
  auto consider = [&](MacroId m) {
    if (holds(s, macros_[m].before)) out.push_back(m);
  };
  for (const MacroId m : unkeyed_) consider(m);
  for (std::size_t w = 0; w < atom_words_; ++w) {
    for (std::uint64_t bits = s[w] & keys_[w]; bits != 0; bits &= bits - 1) {
      const AtomId atom{w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits))};
      for (const MacroId m : keyed_by_[atom]) consider(m);
    }
  }
  std::sort(out.begin(), out.end());  // the same order as testing every macro
  return out;
}

std::optional<State> MacroTask::successor(const State& s, MacroId m) const { return step(s, m, true); }

void MacroTask::apply(State& s, MacroId m) const {
  if (std::optional<State> next = step(s, m, false)) s = std::move(*next);
}

std::optional<State> MacroTask::step(const State& s, MacroId m, bool check) const {
  const MacroAction& macro = macros_[m];
  State next = s;
  if (!macro.numeric()) {
    search::apply(next, macro.start_deletes, macro.start_adds);
    if (macro.inner) {
      if (check && !holds(next, macro.inner_before)) return std::nullopt;
      search::apply(next, macro.inner_start_deletes, macro.inner_start_adds);
      if (check && !holds(next, macro.inner_during)) return std::nullopt;
      search::apply(next, macro.inner_end_deletes, macro.inner_end_adds);
    }
    if (check && !holds(next, macro.during)) return std::nullopt;
    search::apply(next, macro.end_deletes, macro.end_adds);
    return next;
  }
  // The duration is read where the action starts; the updates use it as the plan prints it.
  ground::FluentValues v = values(s);
  const ground::UnitDuration& unit = duration(macro.action);
  const ground::GroundAction& action = task_.action(macro.action);
  std::optional<std::int64_t> units =
      action.duration.depends_on_state() ? ground::duration_in_state(action.duration, unit.lower, unit.upper, v) : unit.lower;
  if (!units) return std::nullopt;
  const Rational duration(*units, kUnitsPerSecond);
  if (check && !ground::holds(macro.numeric_before, v, duration)) return std::nullopt;
  search::apply(next, macro.start_deletes, macro.start_adds);
  if (!ground::apply(macro.start_updates, v, duration)) return std::nullopt;
  if (check && !(holds(next, macro.during) && ground::holds(macro.numeric_during, v, duration))) return std::nullopt;
  search::apply(next, macro.end_deletes, macro.end_adds);
  if (!ground::apply(macro.end_updates, v, duration)) return std::nullopt;
  next.back() = intern(std::move(v));
  return next;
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

SequentialPlan MacroTask::without_useless_actions(std::vector<MacroId> plan) const {
  for (std::size_t i = plan.size(); i-- > 0;) {
    std::vector<MacroId> shorter = plan;
    shorter.erase(shorter.begin() + static_cast<std::ptrdiff_t>(i));
    if (reaches(shorter, task_.goal)) plan = std::move(shorter);
  }
  return actions(plan);
}

SequentialPlan MacroTask::actions(const std::vector<MacroId>& plan) const {
  SequentialPlan out;
  for (const MacroId m : plan) {
    out.actions.push_back(macros_[m].action);
    if (!macros_[m].inner) continue;
    out.inside_previous.resize(out.actions.size(), false);
    out.actions.push_back(*macros_[m].inner);
    out.inside_previous.push_back(true);
  }
  return out;
}

}  // namespace dartplan::solve::search
