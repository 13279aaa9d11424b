#pragma once

// The `causal` encoding: no steps. Each ground action has numbered copies, each copy used or
// not, with its own start and end time; the "horizon" is the number of copies per action. Every
// condition of a used copy chooses the effect that establishes it (its support), which comes
// before it, and nothing may undo that effect until the condition has been read (a window per
// establishing effect). Interfering happenings are ε apart, pairwise. A chain of any length
// costs nothing extra, which is what long train routes need. See README.md beside this file.

#include <z3++.h>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "../common/counted_encoding.hpp"
#include "../common/timed_literals.hpp"
#include "dartplan/encodings/encoding.hpp"
#include "dartplan/ground/interference.hpp"
#include "dartplan/ground/unary_resources.hpp"
#include "dartplan/ground/unit_durations.hpp"

namespace dartplan::encodings {

class CausalEncoding : public CountedEncoding {
 public:
  static constexpr const char* kName = "causal";
  static constexpr const char* kSummary =
      "copies of actions with supports and windows, no steps (long chains: routes through passing loops)";
  // STRIPS with negative conditions, duration bounds, conditional effects (conditions at start
  // and at end), timed initial literals, numeric fluents (increase, decrease, assign) and
  // durations read from them; it takes a plan as a warm start, and executions held fixed
  // (large-neighbourhood search): those are occurrences whose use and times are constants, and
  // only the free actions get copies. The timed literals of one time are such an occurrence
  // too, of no action. Interchangeable objects are used in order of first use.
  static Capabilities capabilities() {
    using ground::TaskFeature;
    return {{{TaskFeature::kDurationInequalities, ""},
             {TaskFeature::kTimedInitialLiterals, "times on the 0.001 grid"},
             {TaskFeature::kNumericFluents,
              "a fluent's value before an event: the latest assignment's or the initial value plus the updates since"},
             {TaskFeature::kConditionalEffects, "conditions at start and at end"},
             {TaskFeature::kStateDurations, "read where the action starts, within the validator's tolerance; at-end constraints on them the grounder refuses"},
             {TaskFeature::kRequiredConcurrency, ""}},
            true,
            true,
            true};
  }

  CausalEncoding(const ground::GroundTask& task, z3::context& context, z3::solver& solver, const EncodingOptions& options);

  // Adds one more copy of every action (the first call adds the first copy).
  void add_step() override;
  std::size_t steps() const override { return copies_; }
  // Every action has at least that many copies.
  std::string no_plan_within(std::size_t steps) const override {
    return "using each action at most " + (steps == 1 ? std::string("once") : std::to_string(steps) + " times");
  }
  std::size_t first_horizon(std::size_t /*relaxed_layers*/) const override { return 1; }
  z3::expr horizon_literal() override;
  std::optional<z3::expr> ordering_literal() const override { return ordered_; }
  // Adds copies where the plan uses an action more often than there are copies.
  z3::expr_vector plan_literals(const std::vector<PlannedAction>& plan) override;
  const z3::expr& makespan() const override { return makespan_; }
  const z3::expr& free_makespan() const override { return free_makespan_; }
  std::vector<ScheduledHappening> schedule(const z3::model& model) const override;
  z3::expr at_most_actions(std::size_t n) const override;
  PredictedCost predicted_cost(std::size_t horizon) const override;

 private:
  using OccurrenceId = StrongId<struct CausalOccurrenceTag>;
  using EventId = StrongId<struct CausalEventTag>;
  // A literal as an id: 2 × atom for the atom, 2 × atom + 1 for its negation.
  using LiteralId = StrongId<struct CausalLiteralTag>;
  // What establishes a literal: an event, or nullopt for the initial state.
  using Producer = std::optional<EventId>;

  struct Occurrence {
    ground::ActionId action;  // unless it is timed
    std::size_t copy;
    z3::expr used;
    z3::expr start;
    z3::expr end;  // == start for an instantaneous action
    // A fixed execution: used, at these times (units); nullopt for a copy to be chosen.
    std::optional<std::pair<std::int64_t, std::int64_t>> fixed;
    // The timed literals of one time (index into timed_events_): fixed, and no action's.
    std::optional<std::size_t> timed = std::nullopt;
    std::vector<EventId> events;  // its start, its end, its conditional effects'
  };
  // A literal's condition on one action, merged over at start / over all / at end.
  struct ConditionTemplate {
    LiteralId literal;
    bool from_end;        // first read at the end (at-end conditions only)
    bool until_end;       // last read at the end
    bool own_start_may_support;  // the action's own start may establish it (not read at start)
  };
  // A conditional effect of an action's start or end. It fires when its condition holds where
  // PDDL 2.1 reads it (at start, at end): `holds` are those reads, `fails` the same reads of each
  // literal's complement, of which one holds when it does not fire.
  struct ConditionalTemplate {
    bool of_end;
    std::size_t index;  // into the happening's conditional effects
    std::vector<ConditionTemplate> holds;
    std::vector<ConditionTemplate> fails;
  };
  // The start or end of an occurrence, or a conditional effect of either (an event of its own at
  // the same time, guarded by its firing): what produces and opposes literals.
  struct Event {
    OccurrenceId occurrence;
    bool is_end;
    z3::expr guard;                                  // it happens: the occurrence is used, or the effect fires
    const ConditionalTemplate* conditional = nullptr;  // for a conditional effect's event
    // A conditional effect with numeric conditions: it does not fire because one is false.
    std::optional<z3::expr> numeric_fails = std::nullopt;
  };
  // After `producer` the literal holds at least until `until`, and no other producer comes
  // before `last_from`: the conditions it supports read it first by then, so each is supported
  // by the latest producer before it (one support per plan, not many).
  struct Window {
    Producer producer;
    z3::expr until;
    z3::expr last_from;
    // For a fixed producer (or the initial state): the tightest constant bounds put on `until`
    // and `last_from` by fixed opposers and producers after it, so far.
    std::int64_t fixed_until = INT64_MAX;
    std::int64_t fixed_from = INT64_MAX;
  };
  struct LiteralUse {
    std::vector<EventId> producers;  // events making it true
    std::vector<EventId> opposers;   // events making it false
    std::vector<Window> windows;
    std::map<Producer, std::size_t> window_of;  // index into windows
  };
  // A condition of one occurrence (nullopt: a literal of a goal disjunct), to be supported.
  struct Need {
    LiteralId literal;
    std::optional<OccurrenceId> occurrence;
    const ConditionTemplate* condition;  // nullptr for a goal literal
    z3::expr guard;   // the occurrence is used, or the goal disjunct is chosen
    z3::expr open;    // the support is a producer not encoded yet
    std::size_t producers_seen = 0;
    bool initial_seen = false;
    std::vector<std::pair<Producer, z3::expr>> choices;  // (producer, its `by` literal)
    // A fixed execution's condition takes, of the fixed producers, only the one that supports
    // it in the fixed part (nullopt inside: the initial state); free producers are all offered.
    std::optional<Producer> fixed_support;
    bool of_fixed = false;
    bool of_conditional = false;  // a read of a conditional effect's condition (or its complement)
  };

  static LiteralId literal_of(ground::AtomId atom, bool positive) {
    return LiteralId{2 * atom.index() + (positive ? 0 : 1)};
  }
  static LiteralId literal_of(const ground::Literal& l) { return literal_of(l.atom, l.positive); }
  const z3::expr& time(EventId event) const;
  const Occurrence& occurrence_of(EventId event) const { return occurrences_[events_[event].occurrence]; }

  void prepare_conditions();
  void prepare_conditionals(ground::ActionId action);
  z3::expr added_beside(EventId deleter, ground::AtomId atom) const;
  void add_fixed_executions();
  std::optional<Producer> fixed_support_of(const Need& need) const;
  bool is_fixed(EventId event) const { return occurrence_of(event).fixed.has_value(); }
  // Happens at a constant time for certain: a fixed occurrence's own event, not a conditional one.
  bool constant(EventId event) const { return is_fixed(event) && events_[event].conditional == nullptr; }
  const ground::EffectList& effects_of(EventId event) const;
  void add_events(OccurrenceId occurrence);
  void add_needs(OccurrenceId occurrence, bool of_fixed);
  void made(EventId event, ground::AtomId atom, bool positive);
  void separate_events(EventId event, EventId other);

  // Numeric fluents (causal_numeric.cpp): the value of a fluent before a time is its initial
  // value, or the latest assignment's, plus the additive updates of the events since. These
  // constraints are rebuilt over all events for each horizon, behind its literal.
  struct FluentValue {
    z3::expr value;
    z3::expr defined;  // the fluent has a value then
  };
  struct NumericWriter {
    EventId event;
    const ground::NumericEffect* effect;
  };
  void add_numeric_constraints(const z3::expr& horizon);
  FluentValue value_before(ground::FluentId fluent, const std::optional<z3::expr>& time);
  z3::expr evaluate(const ground::GroundExpr& e, const std::optional<z3::expr>& time, std::optional<OccurrenceId> occurrence,
                    std::vector<z3::expr>& defined);
  z3::expr holds(const std::vector<ground::NumericCondition>& conditions, const std::optional<z3::expr>& time,
                 std::optional<OccurrenceId> occurrence);
  z3::expr state_duration(OccurrenceId occurrence);
  z3::expr real(const Rational& value) const;
  // Copies of one action (timed literals are no action's).
  static bool same_action(const Occurrence& a, const Occurrence& b) { return !a.timed && !b.timed && a.action == b.action; }
  const std::vector<ground::AtomTouch>& touches_of(EventId event) const;
  void add_timed_events();
  std::int64_t fixed_time(EventId event) const;
  void add_copies(const std::vector<ground::ActionId>& actions);
  void order_interchangeable_objects();
  void find_unary_resources();
  void keep_holders_apart(OccurrenceId first_new);
  void add_occurrence(ground::ActionId action);
  void register_event(EventId event);
  void separate(EventId event, EventId other, std::uint8_t roles, std::uint8_t other_roles);
  const Window& window(LiteralId literal, Producer producer);
  enum class Bound { kUntil, kLastFrom };
  void keep_out(Window& w, Bound bound, EventId event);
  bool may_support(const Need& need, EventId producer) const;
  void extend_support(Need& need);
  std::optional<std::int64_t> read_time(const Need& need,
                                        const IdVector<OccurrenceId, std::optional<std::pair<std::int64_t, std::int64_t>>>& when) const;

  z3::expr eps_;
  z3::expr makespan_;
  z3::expr free_makespan_;

  IdVector<ground::ActionId, ground::UnitDuration> durations_;
  IdVector<ground::HappeningId, std::vector<ground::AtomTouch>> touches_by_happening_;
  IdVector<ground::HappeningId, std::vector<ground::FluentTouch>> fluent_touches_;
  IdVector<ground::FluentId, std::vector<std::pair<EventId, std::uint8_t>>> fluent_touchers_;
  // Rebuilt per horizon: each fluent's writers, and the values already built, by time term.
  IdVector<ground::FluentId, std::vector<NumericWriter>> writers_;
  std::map<std::tuple<bool, unsigned, std::size_t>, FluentValue> values_;
  std::size_t numeric_terms_ = 0;
  std::vector<TimedLiteralEvent> timed_events_;  // by time
  IdVector<ground::ActionId, std::vector<ConditionTemplate>> conditions_;
  IdVector<ground::ActionId, std::vector<ConditionalTemplate>> conditionals_;
  IdVector<LiteralId, bool> initially_;
  IdVector<ground::ActionId, std::vector<OccurrenceId>> copies_of_;  // free copies, in copy order
  IdVector<ground::ActionId, std::vector<OccurrenceId>> fixed_of_;   // fixed executions
  // Unary resources (ground/unary_resources.hpp) as their holders; by action, those it holds.
  std::vector<std::vector<ground::ActionId>> unary_holders_;
  IdVector<ground::ActionId, std::vector<std::size_t>> holds_;

  std::size_t copies_ = 0;  // every action has at least this many copies
  bool goal_encoded_ = false;
  std::size_t extensions_ = 0;  // numbers the literals that chain supports across extensions
  IdVector<OccurrenceId, Occurrence> occurrences_;
  IdVector<EventId, Event> events_;
  IdVector<ground::AtomId, std::vector<std::pair<EventId, std::uint8_t>>> touchers_;  // (event, roles)
  IdVector<LiteralId, LiteralUse> literals_;
  std::vector<Need> needs_;
  std::vector<z3::expr> goal_choices_;  // by goal disjunct
  std::optional<z3::expr> ordered_;     // implies the order of interchangeable objects, if any
};

}  // namespace dartplan::encodings
