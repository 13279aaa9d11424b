#include "dartplan/validate/validator.hpp"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <set>
#include <unordered_map>

#include "dartplan/pddl/errors.hpp"
#include "evaluator.hpp"

namespace dartplan::validate {

using pddl::Condition;
using pddl::Effect;
using pddl::TimeSpec;

const char* to_string(Failure failure) {
  switch (failure) {
    case Failure::kNone: return "none";
    case Failure::kPrecondition: return "precondition";
    case Failure::kInvariant: return "invariant";
    case Failure::kInterference: return "interference";
    case Failure::kDuration: return "duration";
    case Failure::kNumeric: return "numeric";
    case Failure::kGoal: return "goal";
  }
  return "?";
}

namespace {

// Times in messages: exact to the microsecond, at least three decimals.
std::string format_time(const Rational& t) {
  std::string text = t.to_decimal(6);
  while (text.size() > 1 && text.back() == '0' && text[text.size() - 4] != '.') text.pop_back();
  return text;
}

bool uses_continuous_time(const pddl::NumericExpr& expr) {
  if (expr.kind == pddl::NumericExpr::Kind::kContinuousTime) return true;
  return std::any_of(expr.args.begin(), expr.args.end(), uses_continuous_time);
}

// Timed parts may only be joined by `and` and `forall`: then reading a condition at one time
// point at a time is exact.
void check_conjunctive_timing(const Condition& c, bool conjunctive_path) {
  if (c.kind == Condition::Kind::kTimed) {
    if (!conjunctive_path) {
      throw pddl::UnsupportedFeature(c.loc, "a time specifier under 'or', 'not', 'imply' or 'exists' "
                                            "cannot be validated");
    }
    return;
  }
  const bool conjunctive = conjunctive_path && (c.kind == Condition::Kind::kAnd || c.kind == Condition::Kind::kForall);
  for (const Condition& child : c.children) check_conjunctive_timing(child, conjunctive);
}

bool has_over_all(const Condition& c) {
  if (c.kind == Condition::Kind::kTimed && c.time == TimeSpec::kOverAll) return true;
  return std::any_of(c.children.begin(), c.children.end(), has_over_all);
}

void check_effect_supported(const Effect& e) {
  if (e.kind == Effect::Kind::kNumeric && uses_continuous_time(e.value)) {
    throw pddl::UnsupportedFeature(e.loc, "continuous effects (#t) cannot be validated yet");
  }
  if (e.kind == Effect::Kind::kWhen) {
    check_conjunctive_timing(e.condition, true);
    if (has_over_all(e.condition)) {
      throw pddl::UnsupportedFeature(e.loc, "a conditional effect with an 'over all' condition cannot be validated");
    }
  }
  for (const Effect& child : e.children) check_effect_supported(child);
}

enum class EventKind { kStart, kEnd, kInstant, kTimedLiteral };

struct Event {
  Rational time;
  EventKind kind;
  std::size_t index;  // into instances_, or into Problem::timed_literals
};

// One step of the plan being executed.
struct Instance {
  const PlanStep* step;
  const pddl::Action* action;
  Binding binding;
  Rational start;
  Rational end;
  WhenMemo memo;
  std::string name;
};

struct Touch {
  Rational time;
  std::size_t event;
};

using TouchMap = std::unordered_map<GroundKey, Touch, GroundKeyHash>;

class PlanChecker {
 public:
  PlanChecker(const pddl::Domain& domain, const pddl::Problem& problem, const Plan& plan,
              const ValidatorOptions& options)
      : domain_(domain), problem_(problem), plan_(plan), options_(options), eval_(domain, problem) {}

  ValidationReport run() {
    check_supported();
    load_initial_state();
    if (!build_events()) return report_;
    std::size_t first = 0;
    while (first < events_.size()) {
      std::size_t last = first;
      while (last < events_.size() && events_[last].time == events_[first].time) ++last;
      if (!happen(first, last)) return report_;
      first = last;
    }
    check_goal();
    return report_;
  }

 private:
  // ---- set-up -----------------------------------------------------------------------------

  void check_supported() const {
    if (!domain_.derived.empty()) {
      throw pddl::UnsupportedFeature(domain_.derived.front().loc, "derived predicates cannot be validated yet");
    }
    std::set<std::size_t> used;
    for (const PlanStep& step : plan_.steps) used.insert(step.action);
    for (const std::size_t a : used) {
      const pddl::Action& action = domain_.actions[a];
      check_conjunctive_timing(action.condition, true);
      check_effect_supported(action.effect);
    }
  }

  void load_initial_state() {
    const Binding none;
    for (const pddl::Atom& atom : problem_.init_facts) state_.atoms.insert(eval_.ground(atom, none));
    for (const pddl::NumericInit& init : problem_.init_values) {
      state_.values[eval_.ground(init.fluent, none)] = init.value.exact();
    }
  }

  bool build_events() {
    report_.actions = plan_.steps.size();
    for (const PlanStep& step : plan_.steps) {
      Instance instance;
      instance.step = &step;
      instance.action = &domain_.actions[step.action];
      instance.binding.variables = &instance.action->variables;
      instance.binding.values = step.args;
      instance.binding.values.resize(instance.action->variables.size());
      instance.start = step.time;
      instance.end = step.time;
      instance.name = step_name(domain_, problem_, step);
      if (instance.action->durative) {
        if (*step.duration <= Rational(0)) {
          return fail(Failure::kDuration, step.time,
                      instance.name + " (plan line " + std::to_string(step.loc.line) + ") has duration " +
                          format_time(*step.duration) + "; a durative action must last a positive time");
        }
        instance.end = step.time + *step.duration;
      }
      report_.makespan = std::max(report_.makespan, instance.end);
      const std::size_t index = instances_.size();
      instances_.push_back(std::move(instance));
      const Instance& added = instances_.back();
      if (added.action->durative) {
        events_.push_back({added.start, EventKind::kStart, index});
        events_.push_back({added.end, EventKind::kEnd, index});
      } else {
        events_.push_back({added.start, EventKind::kInstant, index});
      }
    }
    for (std::size_t i = 0; i < problem_.timed_literals.size(); ++i) {
      events_.push_back({problem_.timed_literals[i].time.exact(), EventKind::kTimedLiteral, i});
    }
    std::stable_sort(events_.begin(), events_.end(), [](const Event& a, const Event& b) { return a.time < b.time; });
    return true;
  }

  // ---- reporting --------------------------------------------------------------------------

  bool fail(Failure failure, const Rational& time, std::string explanation) {
    report_.failure = failure;
    report_.time = time;
    report_.explanation = std::move(explanation);
    return false;
  }

  std::string describe(std::size_t event_index) const {
    const Event& event = events_[event_index];
    if (event.kind == EventKind::kTimedLiteral) {
      const pddl::TimedLiteral& til = problem_.timed_literals[event.index];
      return "the timed initial literal at " + format_time(event.time) + " (" + (til.positive ? "" : "not ") +
             eval_.atom_text(eval_.ground(til.atom, Binding{})) + ")";
    }
    const Instance& instance = instances_[event.index];
    const std::string where = " (plan line " + std::to_string(instance.step->loc.line) + ")";
    switch (event.kind) {
      case EventKind::kStart: return "the start of " + instance.name + where;
      case EventKind::kEnd: return "the end of " + instance.name + where;
      default: return instance.name + where;
    }
  }

  // "(free p6) is false: deleted at 15.094 by the end of (drive-train ...)".
  std::string with_history(const Evaluator::Explanation& why) const {
    if (!why.atom) return why.text;
    const bool holds = state_.atoms.count(*why.atom) != 0;
    const TouchMap& map = last_atom_[holds ? kAdds : kDeletes];
    const auto last = map.find(*why.atom);
    if (last == map.end()) {
      return why.text + (holds ? " (true from the initial state)" : " (not true initially, and no earlier happening adds it)");
    }
    return why.text + " (" + (holds ? "added" : "deleted") + " at " + format_time(last->second.time) + " by " +
           describe(last->second.event) + ")";
  }

  // ---- one happening: all events at one time ----------------------------------------------

  struct Pending {
    std::size_t event;
    Footprint footprint;
    Changes changes;
  };

  bool happen(std::size_t first, std::size_t last) {
    const Rational& now = events_[first].time;
    std::vector<Pending> pending;
    for (std::size_t e = first; e < last; ++e) {
      Pending p{e, {}, {}};
      if (!prepare(e, p)) return false;
      pending.push_back(std::move(p));
    }
    if (!check_simultaneous(pending) || !check_separation(pending, now)) return false;
    apply(pending, now);
    return check_invariants(first, last, now);
  }

  // Checks the event's conditions in the state before it; computes what it touches and changes.
  bool prepare(std::size_t e, Pending& p) {
    const Event& event = events_[e];
    if (event.kind == EventKind::kTimedLiteral) {
      const pddl::TimedLiteral& til = problem_.timed_literals[event.index];
      GroundKey key = eval_.ground(til.atom, Binding{});
      (til.positive ? p.footprint.adds : p.footprint.deletes).push_back(key);
      (til.positive ? p.changes.adds : p.changes.deletes).push_back(std::move(key));
      return true;
    }
    Instance& instance = instances_[event.index];
    const pddl::Action& action = *instance.action;
    std::optional<TimeSpec> phase;
    if (event.kind == EventKind::kStart) phase = TimeSpec::kAtStart;
    if (event.kind == EventKind::kEnd) phase = TimeSpec::kAtEnd;
    const Rational* duration = action.durative ? &*instance.step->duration : nullptr;
    try {
      if (action.durative && !check_duration(instance, *phase)) return false;
      if (!eval_.holds(action.condition, instance.binding, state_, phase, duration)) {
        const auto why = eval_.explain(action.condition, instance.binding, state_, phase, duration);
        return fail(Failure::kPrecondition, event.time,
                    describe(e) + " at " + format_time(event.time) + ": condition " + with_history(why));
      }
      eval_.reads(action.condition, instance.binding, phase, p.footprint);
      // The invariant counts as read at both ends, so nothing may change it within epsilon.
      if (phase) eval_.reads(action.condition, instance.binding, TimeSpec::kOverAll, p.footprint);
      eval_.effects(action.effect, instance.binding, state_, phase, duration, instance.memo, p.changes, p.footprint);
    } catch (const EvaluationError& error) {
      return fail(Failure::kNumeric, event.time, describe(e) + " at " + format_time(event.time) + ": " + error.what());
    }
    return true;
  }

  bool check_duration(Instance& instance, TimeSpec phase) {
    const Rational& d = *instance.step->duration;
    for (const pddl::DurationConstraint& constraint : instance.action->duration) {
      if ((constraint.time == TimeSpec::kAtEnd) != (phase == TimeSpec::kAtEnd)) continue;
      const Rational required = eval_.value(constraint.value, instance.binding, state_, &d);
      const bool ok = options_.float_durations ? duration_fits_in_doubles(instance, constraint)
                                               : duration_fits(constraint.comparison, d, required, options_.tolerance);
      if (!ok) {
        return fail(Failure::kDuration, instance.start,
                    instance.name + " (plan line " + std::to_string(instance.step->loc.line) + ") has duration " +
                        format_time(d) + ", but its duration must be " + pddl::to_string(constraint.comparison) +
                        " " + format_time(required) + " (tolerance " + format_time(options_.tolerance) + ")");
      }
    }
    return true;
  }

  template <class Num>
  static bool duration_fits(pddl::Comparison comparison, const Num& d, const Num& required, const Num& tolerance) {
    switch (comparison) {
      case pddl::Comparison::kEqual: return (d < required ? required - d : d - required) < tolerance;
      case pddl::Comparison::kLessEqual: return d - required < tolerance;
      case pddl::Comparison::kGreaterEqual: return required - d < tolerance;
      default: return true;
    }
  }

  bool duration_fits_in_doubles(const Instance& instance, const pddl::DurationConstraint& constraint) const {
    const double d = std::strtod(instance.step->duration_text.c_str(), nullptr);
    const double required = eval_.value_double(constraint.value, instance.binding, state_, &d);
    return duration_fits(constraint.comparison, d, required, options_.tolerance.to_double());
  }

  // What an event does to an atom. Two different roles on one atom interfere; equal ones do not.
  enum Role { kReads, kAdds, kDeletes };
  static constexpr std::array<Role, 3> kRoles{kReads, kAdds, kDeletes};
  static const char* verb(Role role) { return role == kReads ? "reads" : role == kAdds ? "adds" : "deletes"; }

  template <class Visit>
  static void for_each_role(const Footprint& footprint, Visit visit) {
    for (const GroundKey& k : footprint.reads) visit(k, kReads);
    for (const GroundKey& k : footprint.adds) visit(k, kAdds);
    for (const GroundKey& k : footprint.deletes) visit(k, kDeletes);
  }

  // Two events of one happening must not interfere: neither may change what the other reads,
  // nor add what the other deletes; two writes to a fluent must both be increase/decrease.
  // Messages are only built for the clash found.
  bool check_simultaneous(const std::vector<Pending>& pending) {
    std::set<std::pair<std::size_t, std::vector<pddl::ObjectId>>> begun;
    for (const Pending& p : pending) {
      const Event& event = events_[p.event];
      if (event.kind == EventKind::kStart || event.kind == EventKind::kInstant) {
        const PlanStep& step = *instances_[event.index].step;
        if (!begun.emplace(step.action, step.args).second) {
          return fail(Failure::kInterference, event.time,
                      describe(p.event) + " happens twice at " + format_time(event.time));
        }
      }
    }
    auto clash = [&](std::size_t earlier, std::size_t later, const std::string& what) {
      return !fail(Failure::kInterference, events_[later].time,
                   describe(earlier) + " and " + describe(later) + " happen at the same time " +
                       format_time(events_[later].time) + " but interfere: " + what);
    };
    std::unordered_map<GroundKey, std::array<std::vector<std::size_t>, 3>, GroundKeyHash> atoms;
    struct FluentRoles {
      std::vector<std::size_t> readers;
      std::vector<std::pair<std::size_t, bool>> writers;
    };
    std::unordered_map<GroundKey, FluentRoles, GroundKeyHash> fluents;
    bool ok = true;
    for (const Pending& p : pending) {
      const std::size_t e = p.event;
      for_each_role(p.footprint, [&](const GroundKey& k, Role mine) {
        if (!ok) return;
        auto& roles = atoms[k];
        for (const Role other : kRoles) {
          if (other == mine) continue;
          for (const std::size_t b : roles[other]) {
            if (b == e) continue;
            ok = !clash(b, e, std::string("one ") + verb(other) + " " + eval_.atom_text(k) + ", which the other " + verb(mine));
            return;
          }
        }
        roles[mine].push_back(e);
      });
      if (!ok) return false;
      for (const GroundKey& k : p.footprint.fluent_reads) {
        FluentRoles& r = fluents[k];
        for (const auto& [writer, additive] : r.writers) {
          if (writer != e) return !clash(writer, e, "one changes " + eval_.fluent_text(k) + ", which the other reads");
        }
        r.readers.push_back(e);
      }
      for (const Footprint::Write& w : p.footprint.fluent_writes) {
        FluentRoles& r = fluents[w.fluent];
        for (const std::size_t reader : r.readers) {
          if (reader != e) return !clash(reader, e, "one reads " + eval_.fluent_text(w.fluent) + ", which the other changes");
        }
        for (const auto& [writer, additive] : r.writers) {
          if (writer != e && !(additive && w.additive)) {
            return !clash(writer, e, "both change " + eval_.fluent_text(w.fluent) + " and not both additively");
          }
        }
        r.writers.emplace_back(e, w.additive);
      }
    }
    return true;
  }

  // Interfering events of different happenings must be at least epsilon apart. The last touch
  // of each atom and fluent is the closest one, so it is enough to look at it.
  bool check_separation(const std::vector<Pending>& pending, const Rational& now) {
    auto too_close = [&](const TouchMap& map, const GroundKey& key, std::size_t e, auto what) {
      const auto it = map.find(key);
      if (it == map.end() || now - it->second.time >= options_.epsilon) return false;
      return !fail(Failure::kInterference, now,
                   describe(it->second.event) + " at " + format_time(it->second.time) + " and " + describe(e) +
                       " at " + format_time(now) + " interfere (" + what() + ") but are only " +
                       format_time(now - it->second.time) + " apart; they must be at least epsilon = " +
                       format_time(options_.epsilon) + " apart");
    };
    for (const Pending& p : pending) {
      const std::size_t e = p.event;
      bool close = false;
      for_each_role(p.footprint, [&](const GroundKey& k, Role mine) {
        for (const Role other : kRoles) {
          if (close || other == mine) continue;
          close = too_close(last_atom_[other], k, e, [&] {
            return std::string("the first ") + verb(other) + " " + eval_.atom_text(k) + ", which the second " + verb(mine);
          });
        }
      });
      if (close) return false;
      for (const GroundKey& k : p.footprint.fluent_reads) {
        if (too_close(last_write_, k, e, [&] { return "the first changes " + eval_.fluent_text(k) + ", which the second reads"; })) {
          return false;
        }
      }
      for (const Footprint::Write& w : p.footprint.fluent_writes) {
        if (too_close(last_fluent_read_, w.fluent, e,
                      [&] { return "the first reads " + eval_.fluent_text(w.fluent) + ", which the second changes"; })) {
          return false;
        }
        const auto additive = last_write_additive_.find(w.fluent);
        const bool both_additive = w.additive && additive != last_write_additive_.end() && additive->second;
        if (!both_additive && too_close(last_write_, w.fluent, e, [&] { return "both change " + eval_.fluent_text(w.fluent); })) {
          return false;
        }
      }
    }
    return true;
  }

  void apply(const std::vector<Pending>& pending, const Rational& now) {
    std::string trace;
    for (const Pending& p : pending) {
      for (const GroundKey& k : p.changes.deletes) {
        state_.atoms.erase(k);
        if (options_.trace) trace += " -" + eval_.atom_text(k);
      }
    }
    for (const Pending& p : pending) {
      for (const GroundKey& k : p.changes.adds) {
        state_.atoms.insert(k);
        if (options_.trace) trace += " +" + eval_.atom_text(k);
      }
      for (const Changes::Assignment& a : p.changes.assignments) {
        Rational& v = state_.values[a.fluent];
        switch (a.op) {
          case pddl::AssignOp::kAssign: v = a.value; break;
          case pddl::AssignOp::kIncrease: v = v + a.value; break;
          case pddl::AssignOp::kDecrease: v = v - a.value; break;
          case pddl::AssignOp::kScaleUp: v = v * a.value; break;
          case pddl::AssignOp::kScaleDown: v = v / a.value; break;
        }
        if (options_.trace) trace += " " + eval_.fluent_text(a.fluent) + "=" + v.to_decimal(3);
      }
    }
    for (const Pending& p : pending) {
      const Touch touch{now, p.event};
      for_each_role(p.footprint, [&](const GroundKey& k, Role role) { last_atom_[role][k] = touch; });
      for (const GroundKey& k : p.footprint.fluent_reads) last_fluent_read_[k] = touch;
      for (const Footprint::Write& w : p.footprint.fluent_writes) {
        last_write_[w.fluent] = touch;
        last_write_additive_[w.fluent] = w.additive;
      }
      if (options_.trace) report_.trace.push_back(format_time(now) + ": " + describe(p.event));
    }
    if (options_.trace) report_.trace.push_back(format_time(now) + ":" + (trace.empty() ? " no change" : trace));
  }

  // Every action running after this happening (started at or before it, ending after it) must
  // find its over-all condition true in the new state: the open interval is covered state by state.
  bool check_invariants(std::size_t first, std::size_t last, const Rational& now) {
    for (std::size_t e = first; e < last; ++e) {
      const Event& event = events_[e];
      if (event.kind == EventKind::kStart) active_.push_back(event.index);
      if (event.kind == EventKind::kEnd) active_.erase(std::find(active_.begin(), active_.end(), event.index));
    }
    for (const std::size_t i : active_) {
      Instance& instance = instances_[i];
      const Rational* duration = &*instance.step->duration;
      try {
        if (eval_.holds(instance.action->condition, instance.binding, state_, TimeSpec::kOverAll, duration)) continue;
        const auto why = eval_.explain(instance.action->condition, instance.binding, state_, TimeSpec::kOverAll, duration);
        return fail(Failure::kInvariant, now,
                    "the over-all condition of " + instance.name + " (plan line " +
                        std::to_string(instance.step->loc.line) + ", running from " + format_time(instance.start) +
                        " to " + format_time(instance.end) + ") breaks at " + format_time(now) + ": " +
                        with_history(why));
      } catch (const EvaluationError& error) {
        return fail(Failure::kNumeric, now, "the over-all condition of " + instance.name + ": " + error.what());
      }
    }
    return true;
  }

  void check_goal() {
    Binding binding;
    binding.variables = &problem_.goal_variables;
    binding.values.resize(problem_.goal_variables.size());
    try {
      const Condition& goal = problem_.goal;
      if (!eval_.holds(goal, binding, state_, std::nullopt, nullptr)) {
        // Name every unmet conjunct of the goal, not only the first.
        std::vector<const Condition*> parts;
        if (goal.kind == Condition::Kind::kAnd) {
          for (const Condition& c : goal.children) parts.push_back(&c);
        } else {
          parts.push_back(&goal);
        }
        std::string unmet;
        for (const Condition* c : parts) {
          if (eval_.holds(*c, binding, state_, std::nullopt, nullptr)) continue;
          unmet += (unmet.empty() ? "" : "; ") + with_history(eval_.explain(*c, binding, state_, std::nullopt, nullptr));
        }
        fail(Failure::kGoal, report_.makespan, "the goal does not hold at the end of the plan: " + unmet);
        return;
      }
      if (problem_.metric) {
        report_.metric = eval_.value(problem_.metric->expression, binding, state_, nullptr, &report_.makespan);
      }
    } catch (const EvaluationError& error) {
      fail(Failure::kNumeric, report_.makespan, std::string("the goal or metric: ") + error.what());
    }
  }

  const pddl::Domain& domain_;
  const pddl::Problem& problem_;
  const Plan& plan_;
  const ValidatorOptions& options_;
  Evaluator eval_;
  WorldState state_;
  std::vector<Instance> instances_;
  std::vector<Event> events_;
  std::vector<std::size_t> active_;  // durative instances between their start and end
  std::array<TouchMap, 3> last_atom_;  // by Role: the last read, add and delete of each atom
  TouchMap last_fluent_read_, last_write_;
  std::unordered_map<GroundKey, bool, GroundKeyHash> last_write_additive_;
  ValidationReport report_;
};

}  // namespace

ValidationReport validate_plan(const pddl::Domain& domain, const pddl::Problem& problem, const Plan& plan,
                               const ValidatorOptions& options) {
  return PlanChecker(domain, problem, plan, options).run();
}

}  // namespace dartplan::validate
