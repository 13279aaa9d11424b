#pragma once

// What the step-based encodings share: states of atoms after each step, happening occurrences
// per step with their conditions and effects, running actions with their start time carried
// forward, invariants, ε-separation through per-atom last-touch times, the makespan and the
// goal. Subclasses decide the time variable of an occurrence and which occurrences of a step
// may happen together. Timed initial literals are occurrences too, fixed at their time, each
// exactly once. See encodings/parallel/README.md for the formulas.

#include <z3++.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "counted_encoding.hpp"
#include "timed_literals.hpp"
#include "dartplan/encodings/encoding.hpp"
#include "dartplan/ground/ground_task.hpp"
#include "dartplan/ground/interference.hpp"
#include "dartplan/ground/unit_durations.hpp"

namespace dartplan::encodings {

class StepEncoding : public CountedEncoding {
 public:
  StepEncoding(const ground::GroundTask& task, z3::context& context, z3::solver& solver, const EncodingOptions& options);

  // Conditional effects at start and at end, timed initial literals; no numeric fluents.
  static Capabilities capabilities() {
    using ground::TaskFeature;
    return {{{TaskFeature::kDurationInequalities, ""},
             {TaskFeature::kTimedInitialLiterals, "times on the 0.001 grid"},
             {TaskFeature::kConditionalEffects, "conditions at start and at end"},
             {TaskFeature::kRequiredConcurrency, ""}},
            false,
            false};
  }

  void add_step() override;
  std::size_t steps() const override { return steps_; }
  z3::expr horizon_literal() override;
  const z3::expr& makespan() const override { return makespan_; }
  std::vector<ScheduledHappening> schedule(const z3::model& model) const override;
  z3::expr at_most_actions(std::size_t n) const override;
  PredictedCost predicted_cost(std::size_t horizon) const override;

 protected:
  struct Occurrence {
    ground::HappeningId happening;  // unless it is a timed event
    z3::expr x;                     // it happens at this step
    z3::expr t;                     // when (units)
    std::optional<std::size_t> event;  // index into timed_events_: the timed literals of one time
  };
  // One occurrence's touch of an atom at the step being built.
  struct Touch {
    std::size_t occurrence;  // index into the step's occurrences
    std::uint8_t roles;
  };
  // Who touches which atom at one step: `touched` lists the atoms, `by_atom` who and how.
  struct StepTouches {
    std::vector<ground::AtomId> touched;
    IdVector<ground::AtomId, std::vector<Touch>> by_atom;
  };

  // The time of an occurrence at step `k`; `name` names it if it is a variable of its own.
  virtual z3::expr occurrence_time(std::size_t k, const std::string& name) = 0;
  // Constrains which occurrences of step `k` may happen together.
  virtual void exclude_within_step(std::size_t k, const std::vector<Occurrence>& occurrences,
                                   const StepTouches& touches) = 0;

 private:
  using State = IdVector<ground::AtomId, z3::expr>;
  // The timed initial literals of one time, and whether they have happened at a step so far.
  struct TimedEvent {
    TimedLiteralEvent event;
    z3::expr occurred;
  };
  // An effect list and the literal with which it fires at the step being built.
  struct Firing {
    z3::expr when;
    const ground::EffectList* effects;
  };

  z3::expr holds(const ground::Conjunction& c, const State& state) const;
  z3::expr any_of(const std::vector<z3::expr>& literals) const;
  void make_timed_events();
  const std::vector<ground::AtomTouch>& touches_of(const Occurrence& o) const;
  std::vector<Occurrence> make_occurrences(std::size_t k);
  std::vector<Firing> constrain_occurrences(const std::vector<Occurrence>& occurrences, const State& before);
  StepTouches collect_touches(const std::vector<Occurrence>& occurrences) const;
  State next_state(const std::vector<Firing>& firings, const StepTouches& touches, const State& before,
                   const std::string& suffix);
  void carry_executions(const std::vector<Occurrence>& occurrences, const State& before, const std::string& suffix);
  void separate(ground::AtomId atom, const std::vector<Touch>& touches, const std::vector<Occurrence>& occurrences,
                std::size_t k);

  IdVector<ground::ActionId, ground::UnitDuration> durations_;
  IdVector<ground::HappeningId, std::vector<ground::AtomTouch>> touches_by_happening_;
  std::vector<TimedEvent> timed_events_;  // by time

  std::size_t steps_ = 0;
  std::vector<State> states_;                         // by step
  std::vector<std::vector<Occurrence>> occurrences_;  // by step (from 1; index 0 empty)
  IdVector<ground::ActionId, z3::expr> running_;      // executing after the last step
  IdVector<ground::ActionId, z3::expr> started_at_;   // start time of that execution
  IdVector<ground::ActionId, z3::expr> ended_at_;     // end time of the last execution
  // By action, by conditional effect of its end: whether its at-start condition held at the
  // start of the current execution.
  IdVector<ground::ActionId, std::vector<z3::expr>> start_condition_held_;
  IdVector<ground::AtomId, z3::expr> last_read_, last_add_, last_delete_;  // latest touch so far
  z3::expr makespan_;
  z3::expr no_touch_;  // the "latest touch" before any: -ε, so anything at time >= 0 is after it
  // By happening, for the step being built: its index among the step's occurrences.
  IdVector<ground::HappeningId, std::optional<std::size_t>> occurrence_index_;
};

}  // namespace dartplan::encodings
