#pragma once

// What the step-based encodings share: states of atoms after each step, happening occurrences
// per step with their conditions and effects, running actions with their start time carried
// forward, invariants, ε-separation through per-atom last-touch times, the makespan and the
// goal. Subclasses decide the time variable of an occurrence and which occurrences of a step
// may happen together. See encodings/parallel/README.md for the formulas.

#include <z3++.h>

#include <cstdint>
#include <string>
#include <vector>

#include "dartplan/encodings/encoding.hpp"
#include "dartplan/ground/ground_task.hpp"
#include "counted_encoding.hpp"
#include "touches.hpp"

namespace dartplan::encodings {

class StepEncoding : public CountedEncoding {
 public:
  StepEncoding(const ground::GroundTask& task, z3::context& context, z3::solver& solver, const EncodingOptions& options);

  void add_step() override;
  std::size_t steps() const override { return steps_; }
  z3::expr horizon_literal() override;
  const z3::expr& makespan() const override { return makespan_; }
  std::vector<ScheduledHappening> schedule(const z3::model& model) const override;
  z3::expr at_most_actions(std::size_t n) const override;

 protected:
  struct Occurrence {
    ground::HappeningId happening;
    z3::expr x;  // it happens at this step
    z3::expr t;  // when (units)
  };
  struct Touch {
    std::uint32_t occurrence;  // index into the step's occurrences
    std::uint8_t roles;
  };

  // The time variable of happening `h` at step `k`.
  virtual z3::expr occurrence_time(std::size_t k, ground::HappeningId h) = 0;
  // Constrains which occurrences of step `k` may happen together; `touches[a]` lists, for each
  // atom touched at this step (`touched`), who touches it and how.
  virtual void exclude_within_step(std::size_t k, const std::vector<Occurrence>& occurrences,
                                   const std::vector<std::uint32_t>& touched,
                                   const std::vector<std::vector<Touch>>& touches) = 0;



 private:
  void prepare();
  z3::expr holds(const ground::Conjunction& c, const std::vector<z3::expr>& state) const;
  z3::expr any_of(const std::vector<z3::expr>& literals) const;
  void separate(std::uint32_t atom, const std::vector<Touch>& touches, const std::vector<Occurrence>& occurrences,
                std::size_t k);

  std::vector<UnitDuration> durations_;
  std::vector<std::vector<AtomTouch>> touches_by_happening_;
  std::vector<std::uint32_t> happening_layer_;

  std::size_t steps_ = 0;
  std::vector<std::vector<z3::expr>> states_;       // by step, by atom
  std::vector<std::vector<Occurrence>> occurrences_;  // by step (from 1; index 0 empty)
  std::vector<z3::expr> running_;                   // by action: executing after the last step
  std::vector<z3::expr> started_at_;                // by action: start time of that execution
  std::vector<z3::expr> ended_at_;                  // by action: end time of the last execution
  // By action, by conditional effect of its end: whether its at-start condition held at the
  // start of the current execution.
  std::vector<std::vector<z3::expr>> start_condition_held_;
  std::vector<z3::expr> last_read_, last_add_, last_delete_;  // by atom: latest touch so far
  z3::expr makespan_;
  z3::expr no_touch_;  // the "latest touch" before any: -ε, so anything at time >= 0 is after it
  std::vector<std::int32_t> occurrence_index_;  // by happening, for the step being built
};

}  // namespace dartplan::encodings
