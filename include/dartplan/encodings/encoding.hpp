#pragma once

// The interface every SMT encoding of a ground task implements. An encoding adds one step at a
// time to a Z3 solver it is given, so the solve loop lengthens the horizon incrementally; the
// goal of the current horizon is behind an assumption literal, so lengthening it keeps what the
// solver learned. Times are integers in units of the printing resolution (core/time_units.hpp).
// Encodings are found through the registry (registry.hpp); each lives in its own folder under
// encodings/ with a README that states its formula.

#include <z3++.h>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "dartplan/core/strong_id.hpp"
#include "dartplan/ground/ground_task.hpp"
#include "dartplan/ground/task_features.hpp"

namespace dartplan::encodings {

// A ground task with something an encoding cannot express; the message names the construct,
// where it is, and which encodings take it.
class UnsupportedTask : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

// An execution held fixed, at its time and with its duration (units): the rest of a plan, while
// large-neighbourhood search asks for a better plan of a part of it.
struct FixedExecution {
  ground::ActionId action;
  std::int64_t start = 0;
  std::int64_t duration = 0;
};

struct EncodingOptions {
  std::int64_t epsilon_units = 1;  // ε in units of the resolution (at least 1)
  // By happening: no occurrence is earlier than this (units), INT64_MAX: none; empty: no bounds.
  IdVector<ground::HappeningId, std::int64_t> earliest;
  // By happening: no plan that holds it ends earlier than its time plus this (units); a freed
  // part (with `fixed`) none earlier than that either. Empty: no bounds.
  IdVector<ground::HappeningId, std::int64_t> to_end;
  // Executions in every model as they are; only the actions marked in `free_actions` (all, if it
  // is empty) are encoded to be chosen. Only encodings with Capabilities::fixed_executions take
  // either.
  std::vector<FixedExecution> fixed;
  IdVector<ground::ActionId, bool> free_actions;
  // Classes of interchangeable objects (ground::ObjectSymmetry): an encoding may admit only the
  // plans that use each class's objects in order of first use (the causal encoding does), as
  // renaming them turns any plan into such a one of the same makespan. Not with `fixed`.
  std::vector<std::vector<pddl::ObjectId>> interchangeable;
};

// What an encoding can do beyond the interface's minimum, declared by each encoding class as
// `static Capabilities capabilities()` and read by the solve loop and the conformance tests.
struct Capabilities {
  std::vector<ground::FeatureSupport> features;  // the constructs of task_features.hpp it expresses
  bool warm_start = false;                       // plan_literals() works
  bool fixed_executions = false;                 // EncodingOptions::fixed and free_actions are honoured
  bool orders_interchangeable = false;           // EncodingOptions::interchangeable is honoured
};

// One happening of the plan the model describes: which, when (in units), at which step.
struct ScheduledHappening {
  ground::HappeningId happening;
  std::int64_t time = 0;
  std::size_t step = 0;
};

// An action of a plan found by other means, when it starts and how long it runs (units; 0 for
// an instantaneous action).
struct PlannedAction {
  ground::ActionId action;
  std::int64_t start = 0;
  std::int64_t duration = 0;
};

struct EncodingSize {
  std::size_t bool_vars = 0;
  std::size_t int_vars = 0;
  std::size_t assertions = 0;
  std::size_t occurrences = 0;  // (happening, step) pairs encoded
  EncodingSize& operator+=(const EncodingSize& other);
};

// What encoding a horizon is expected to cost before it is encoded: the formula's assertions
// and the seconds to build them (each encoding's own measured rates; a guide for whether to
// start, not a limit).
struct PredictedCost {
  double assertions = 0;
  double seconds = 0;
};

class Encoding {
 public:
  virtual ~Encoding() = default;
  Encoding() = default;
  Encoding(const Encoding&) = delete;
  Encoding& operator=(const Encoding&) = delete;

  // Adds the next step (the first call adds step 1).
  virtual void add_step() = 0;
  virtual std::size_t steps() const = 0;
  // What an unsatisfiable horizon of `steps` proves, as the end of "no plan ...": step
  // encodings "with 12 steps or fewer"; others say what their horizon bounds.
  virtual std::string no_plan_within(std::size_t steps) const { return "with " + std::to_string(steps) + " steps or fewer"; }
  // The horizon to try first, given the relaxed layer of the goal: step encodings need at least
  // that many steps; other encodings count their horizon differently.
  virtual std::size_t first_horizon(std::size_t relaxed_layers) const { return relaxed_layers; }
  // Assumed, this literal requires the goal to hold after the last step and every started
  // action to have ended by then.
  virtual z3::expr horizon_literal() = 0;
  // Only where capabilities().warm_start: literals that, assumed, make the model this plan
  // (each action started at its time, in the order given), so a plan found by other means can
  // start the search. It may add steps or copies the plan needs; call it before taking the
  // horizon literal of the current horizon. The base class throws std::logic_error.
  virtual z3::expr_vector plan_literals(const std::vector<PlannedAction>& plan);
  // Where the encoding orders interchangeable objects (EncodingOptions::interchangeable): the
  // literal that, assumed, admits only the plans using them in order of first use; without it,
  // any plan. nullopt: nothing is ordered. The order prunes proofs, but a first plan is found
  // faster without it (IPC match-cellar 4, causal: none in 40 s ordered, 14.6 s free).
  virtual std::optional<z3::expr> ordering_literal() const { return std::nullopt; }
  // The makespan (in units): the time of the last happening.
  virtual const z3::expr& makespan() const = 0;
  // The time of the last happening of the free actions (units): with executions held fixed,
  // how late the freed part of a plan ends; the makespan where nothing is fixed.
  virtual const z3::expr& free_makespan() const { return makespan(); }
  virtual std::vector<ScheduledHappening> schedule(const z3::model& model) const = 0;
  // A constraint: at most `n` actions are started (or happen, if instantaneous) in the plan.
  virtual z3::expr at_most_actions(std::size_t n) const = 0;
  virtual EncodingSize size() const = 0;
  // The cost of encoding every horizon up to `horizon` from nothing.
  virtual PredictedCost predicted_cost(std::size_t horizon) const = 0;
};

}  // namespace dartplan::encodings
