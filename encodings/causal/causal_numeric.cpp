// Numeric fluents in the causal encoding: a fluent's value before a time, as a term over the
// events' guards and times (see README.md beside this file, "Numeric fluents").

#include <algorithm>

#include "causal_encoding.hpp"

namespace dartplan::encodings {

using ground::FluentId;
using ground::GroundAction;
using ground::GroundExpr;
using ground::GroundFluent;

z3::expr CausalEncoding::real(const Rational& value) const {
  return context_.real_val((value.numerator() + "/" + value.denominator()).c_str());
}

// Every event's numeric effects, by fluent; then every numeric condition, invariant, state
// duration and numeric goal over them, behind `horizon` (the events of a later horizon rebuild
// them all, behind its own literal).
void CausalEncoding::add_numeric_constraints(const z3::expr& horizon) {
  writers_.assign(task_.fluents.size(), {});
  values_.clear();
  for (const EventId e : events_.ids()) {
    if (occurrence_of(e).timed) continue;
    for (const ground::NumericEffect& effect : effects_of(e).numeric) writers_[effect.fluent].push_back({e, &effect});
  }
  for (const OccurrenceId o : occurrences_.ids()) {
    const Occurrence& occurrence = occurrences_[o];
    if (occurrence.timed) continue;
    const GroundAction& action = task_.action(occurrence.action);
    const z3::expr used = horizon && occurrence.used;
    const ground::Happening& start = task_.happening(action.start);
    if (!start.condition.numeric.empty()) add(z3::implies(used, holds(start.condition.numeric, occurrence.start, o)));
    if (action.durative) {
      const ground::Happening& end = task_.happening(action.end);
      if (!end.condition.numeric.empty()) add(z3::implies(used, holds(end.condition.numeric, occurrence.end, o)));
      if (!action.invariant.numeric.empty()) {
        // Throughout: after the start's effects, and after every update strictly inside.
        add(z3::implies(used, holds(action.invariant.numeric, occurrence.start + 1, o)));
        std::vector<FluentId> read;
        auto collect = [&](auto& self, const GroundExpr& x) -> void {
          if (x.kind == GroundExpr::Kind::kFluent) read.push_back(x.fluent);
          for (const GroundExpr& arg : x.args) self(self, arg);
        };
        for (const ground::NumericCondition& c : action.invariant.numeric) {
          collect(collect, c.lhs);
          collect(collect, c.rhs);
        }
        std::sort(read.begin(), read.end());
        read.erase(std::unique(read.begin(), read.end()), read.end());
        for (const FluentId f : read) {
          for (const NumericWriter& w : writers_[f]) {
            if (events_[w.event].occurrence == o) continue;
            const z3::expr& t = time(w.event);
            add(z3::implies(used && events_[w.event].guard && occurrence.start < t && t < occurrence.end,
                            holds(action.invariant.numeric, t + 1, o)));
          }
        }
      }
      if (action.duration.depends_on_state()) add(z3::implies(used, state_duration(o)));
    }
    for (const EventId e : occurrence.events) {
      const ConditionalTemplate* conditional = events_[e].conditional;
      if (conditional == nullptr || !events_[e].numeric_fails) continue;
      const ground::Happening& h = task_.happening(conditional->of_end ? action.end : action.start);
      const ground::ConditionalEffect& effect = h.conditional[conditional->index];
      z3::expr numeric = holds(effect.at_start.numeric, occurrence.start, o);
      if (conditional->of_end) numeric = numeric && holds(effect.at_end.numeric, occurrence.end, o);
      add(z3::implies(horizon && events_[e].guard, numeric));
      add(z3::implies(horizon && *events_[e].numeric_fails, !numeric));
    }
  }
  // Updating a fluent that has no value is an error, as reading it is (an assignment first is not).
  for (const FluentId f : task_.fluents.ids()) {
    if (task_.fluents[f].initial) continue;
    std::optional<EventId> last;
    for (const NumericWriter& w : writers_[f]) {
      if (last == w.event) continue;
      last = w.event;
      if (w.effect->op != pddl::AssignOp::kAssign) {
        add(z3::implies(horizon && events_[w.event].guard, value_before(f, time(w.event)).defined));
      }
    }
  }
  for (std::size_t d = 0; d < task_.goal.size(); ++d) {
    if (!task_.goal[d].numeric.empty()) add(z3::implies(horizon && goal_choices_[d], holds(task_.goal[d].numeric, std::nullopt, std::nullopt)));
  }
}

// The fluent's value before `time` (nullopt: after every event): the latest assignment before
// it (scale-up and scale-down assign the value times or by the amount), or the initial value,
// plus the increases and decreases between. Events at one time that touch a fluent in ways
// that interfere are ε apart, so `<` orders them; a happening's own updates come after its
// reads. Each value is a variable of its own, named before it is defined: an update's amount
// may read the fluent before its own happening, which the sum leaves out but still mentions.
CausalEncoding::FluentValue CausalEncoding::value_before(FluentId fluent, const std::optional<z3::expr>& time) {
  const std::tuple<bool, unsigned, std::size_t> key{time.has_value(), time ? time->id() : 0U, fluent.index()};
  if (const auto it = values_.find(key); it != values_.end()) return it->second;
  const std::string tag = std::to_string(fluent.index()) + "_" + std::to_string(++numeric_terms_);
  const FluentValue out{context_.real_const(("v" + tag).c_str()), context_.bool_const(("defined" + tag).c_str())};
  size_.int_vars += 1;  // a number, counted with the integers
  size_.bool_vars += 1;
  values_.emplace(key, out);
  const std::vector<NumericWriter> writers = writers_[fluent];
  auto before = [&](EventId e) { return time ? events_[e].guard && this->time(e) < *time : events_[e].guard; };
  std::vector<z3::expr> defined;
  // An update's amount and an assignment's value are read in the state before its happening.
  auto read = [&](const NumericWriter& w) {
    return evaluate(w.effect->value, this->time(w.event), events_[w.event].occurrence, defined);
  };
  // One write per event: its updates of the fluent applied in order, as the validator applies
  // them (an assignment then a decrease in one happening leaves the difference), each amount
  // read in the state before. Only additive ones: an update by their sum; else an assignment.
  std::vector<std::pair<const NumericWriter*, z3::expr>> assigns;
  std::vector<std::pair<const NumericWriter*, z3::expr>> updates;
  for (std::size_t i = 0; i < writers.size();) {
    std::size_t j = i;
    bool additive = true;
    for (; j < writers.size() && writers[j].event == writers[i].event; ++j) {
      const pddl::AssignOp op = writers[j].effect->op;
      additive = additive && (op == pddl::AssignOp::kIncrease || op == pddl::AssignOp::kDecrease);
    }
    std::optional<z3::expr> folded;
    if (additive) {
      folded = context_.real_val(0);
    } else {
      const FluentValue old = value_before(fluent, this->time(writers[i].event));
      defined.push_back(old.defined);
      folded = old.value;
    }
    for (std::size_t k = i; k < j; ++k) {
      const z3::expr amount = read(writers[k]);
      switch (writers[k].effect->op) {
        case pddl::AssignOp::kIncrease: folded = *folded + amount; break;
        case pddl::AssignOp::kDecrease: folded = *folded - amount; break;
        case pddl::AssignOp::kAssign: folded = amount; break;
        case pddl::AssignOp::kScaleUp: folded = *folded * amount; break;
        case pddl::AssignOp::kScaleDown: folded = *folded / amount; break;
      }
    }
    (additive ? updates : assigns).emplace_back(&writers[i], *folded);
    i = j;
  }
  const GroundFluent& g = task_.fluents[fluent];
  auto since = [&](const std::optional<z3::expr>& from) {
    z3::expr sum = context_.real_val(0);
    for (const auto& [w, value] : updates) {
      z3::expr in = before(w->event);
      if (from) in = in && *from < this->time(w->event);
      sum = sum + z3::ite(in, value, context_.real_val(0));
    }
    return sum;
  };
  z3::expr none = context_.bool_val(true);
  for (const auto& [a, assigned] : assigns) none = none && !before(a->event);
  z3::expr value = z3::ite(none, (g.initial ? real(*g.initial) : context_.real_val(0)) + since(std::nullopt), context_.real_val(0));
  for (const auto& [a, assigned] : assigns) {
    z3::expr latest = before(a->event);
    const z3::expr& ta = this->time(a->event);
    for (const auto& [other, unused] : assigns) {
      if (other != a) latest = latest && !(before(other->event) && ta < this->time(other->event));
    }
    value = value + z3::ite(latest, assigned + since(ta), context_.real_val(0));
  }
  add(out.value == value);
  z3::expr is_defined = g.initial ? context_.bool_val(true) : !none;
  for (const z3::expr& d : defined) is_defined = is_defined && d;
  add(out.defined == is_defined);
  return out;
}

// The expression's value read before `time`; ?duration is the occurrence's.
z3::expr CausalEncoding::evaluate(const GroundExpr& e, const std::optional<z3::expr>& time,
                                  std::optional<OccurrenceId> occurrence, std::vector<z3::expr>& defined) {
  auto arg = [&](std::size_t i) { return evaluate(e.args[i], time, occurrence, defined); };
  switch (e.kind) {
    case GroundExpr::Kind::kConstant: return real(e.constant);
    case GroundExpr::Kind::kFluent: {
      const FluentValue v = value_before(e.fluent, time);
      defined.push_back(v.defined);
      return v.value;
    }
    case GroundExpr::Kind::kDuration: {
      if (!occurrence || !task_.action(occurrences_[*occurrence].action).durative) {
        throw UnsupportedTask("?duration outside a durative action's conditions and effects");
      }
      const Occurrence& o = occurrences_[*occurrence];
      return z3::to_real(o.end - o.start) / context_.real_val(1000);
    }
    case GroundExpr::Kind::kTotalTime:
      throw UnsupportedTask("the causal encoding does not support #t or total-time in conditions and effects");
    case GroundExpr::Kind::kAdd: return arg(0) + arg(1);
    case GroundExpr::Kind::kSubtract: return arg(0) - arg(1);
    case GroundExpr::Kind::kMultiply: return arg(0) * arg(1);
    case GroundExpr::Kind::kDivide: return arg(0) / arg(1);
    case GroundExpr::Kind::kNegate: return -arg(0);
  }
  return context_.real_val(0);
}

z3::expr CausalEncoding::holds(const std::vector<ground::NumericCondition>& conditions, const std::optional<z3::expr>& time,
                               std::optional<OccurrenceId> occurrence) {
  z3::expr all = context_.bool_val(true);
  for (const ground::NumericCondition& c : conditions) {
    std::vector<z3::expr> defined;
    const z3::expr l = evaluate(c.lhs, time, occurrence, defined);
    const z3::expr r = evaluate(c.rhs, time, occurrence, defined);
    switch (c.comparison) {
      case pddl::Comparison::kLess: all = all && l < r; break;
      case pddl::Comparison::kLessEqual: all = all && l <= r; break;
      case pddl::Comparison::kEqual: all = all && l == r; break;
      case pddl::Comparison::kGreaterEqual: all = all && l >= r; break;
      case pddl::Comparison::kGreater: all = all && l > r; break;
    }
    for (const z3::expr& d : defined) all = all && d;
  }
  return all;
}

// A duration read from the state at the start, in units: as the validator checks it, within
// its tolerance (0.001, one unit) of the value for `=`, and no more than that past a bound.
z3::expr CausalEncoding::state_duration(OccurrenceId occurrence) {
  const Occurrence& o = occurrences_[occurrence];
  const GroundAction& action = task_.action(o.action);
  const z3::expr d = z3::to_real(o.end - o.start);
  z3::expr all = context_.bool_val(true);
  for (const ground::StateDuration& c : action.duration.by_state) {
    std::vector<z3::expr> defined;
    const z3::expr v = evaluate(c.value, o.start, occurrence, defined) * context_.real_val(1000);
    const z3::expr one = context_.real_val(1);
    switch (c.comparison) {
      case pddl::Comparison::kEqual: all = all && d - v < one && v - d < one; break;
      case pddl::Comparison::kLessEqual:
      case pddl::Comparison::kLess: all = all && d - v < one; break;
      case pddl::Comparison::kGreaterEqual:
      case pddl::Comparison::kGreater: all = all && v - d < one; break;
    }
    for (const z3::expr& x : defined) all = all && x;
  }
  return all;
}

}  // namespace dartplan::encodings
