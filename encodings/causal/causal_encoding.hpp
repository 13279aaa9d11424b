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
#include <vector>

#include "../common/counted_encoding.hpp"
#include "../common/touches.hpp"
#include "dartplan/encodings/encoding.hpp"

namespace dartplan::encodings {

class CausalEncoding : public CountedEncoding {
 public:
  CausalEncoding(const ground::GroundTask& task, z3::context& context, z3::solver& solver, const EncodingOptions& options);

  std::string name() const override { return "causal"; }
  // Adds one more copy of every action (the first call adds the first copy).
  void add_step() override;
  std::size_t steps() const override { return copies_; }
  std::size_t first_horizon(std::size_t /*relaxed_layers*/) const override { return 1; }
  z3::expr horizon_literal() override;
  // Adds copies where the plan uses an action more often than there are copies.
  std::optional<z3::expr_vector> plan_literals(const std::vector<PlannedAction>& plan) override;
  const z3::expr& makespan() const override { return makespan_; }
  std::vector<ScheduledHappening> schedule(const z3::model& model) const override;
  z3::expr at_most_actions(std::size_t n) const override;

 private:
  static constexpr std::int32_t kInitially = -1;  // the initial state, as a producer

  struct Occurrence {
    std::uint32_t action;
    std::uint32_t copy;
    z3::expr used;
    z3::expr start;
    z3::expr end;  // == start for an instantaneous action
  };
  struct Event {
    std::uint32_t occurrence;
    bool is_end;
  };
  // A literal's condition on one action, merged over at start / over all / at end.
  struct ConditionTemplate {
    std::uint32_t literal;
    bool from_end;        // first read at the end (at-end conditions only)
    bool until_end;       // last read at the end
    bool own_start_may_support;  // the action's own start may establish it (not read at start)
  };
  // After `producer` (an event, or kInitially) the literal holds at least until `until`, and no
  // other producer comes before `last_from`: the conditions it supports read it first by then,
  // so each is supported by the latest producer before it (one support per plan, not many).
  struct Window {
    std::int32_t producer;
    z3::expr until;
    z3::expr last_from;
  };
  struct LiteralUse {
    std::vector<std::uint32_t> producers;  // events making it true
    std::vector<std::uint32_t> opposers;   // events making it false
    std::vector<Window> windows;
    std::map<std::int32_t, std::size_t> window_of;  // producer -> index into windows
  };
  // A condition of one occurrence, or one literal of a goal disjunct, to be supported.
  struct Need {
    std::uint32_t literal;
    std::int32_t occurrence;  // -1 for a goal literal
    const ConditionTemplate* condition;  // nullptr for a goal literal
    z3::expr guard;   // the occurrence is used, or the goal disjunct is chosen
    z3::expr open;    // the support is a producer not encoded yet
    std::size_t producers_seen = 0;
    bool initial_seen = false;
    std::vector<std::pair<std::int32_t, z3::expr>> choices;  // (producer, its `by` literal)
  };

  static std::uint32_t literal_of(const ground::Literal& l) { return 2 * l.atom.value + (l.positive ? 0 : 1); }
  const z3::expr& time(std::uint32_t event) const;

  void prepare();
  void add_copies(const std::vector<std::uint32_t>& actions);
  void add_occurrence(std::uint32_t action);
  void register_event(std::uint32_t event);
  void separate(std::uint32_t event, std::uint32_t other, std::uint8_t roles, std::uint8_t other_roles);
  const Window& window(std::uint32_t literal, std::int32_t producer);
  void keep_out(const Window& w, const z3::expr& bound, std::uint32_t event);
  bool may_support(const Need& need, std::uint32_t producer) const;
  void extend_support(Need& need);

  z3::expr eps_;
  z3::expr makespan_;

  std::vector<UnitDuration> durations_;
  std::vector<std::vector<AtomTouch>> touches_by_happening_;
  std::vector<std::vector<ConditionTemplate>> conditions_;  // by action
  std::vector<bool> initially_;                            // by literal
  std::vector<std::vector<std::uint32_t>> copies_of_;       // by action: its occurrences, in copy order

  std::size_t copies_ = 0;  // every action has at least this many copies
  bool goal_encoded_ = false;
  std::size_t extensions_ = 0;  // numbers the literals that chain supports across extensions
  std::vector<Occurrence> occurrences_;
  std::vector<Event> events_;
  std::vector<std::vector<std::pair<std::uint32_t, std::uint8_t>>> touchers_;  // by atom: (event, roles)
  std::vector<LiteralUse> literals_;  // by literal
  std::vector<Need> needs_;
  std::vector<z3::expr> goal_choices_;  // by goal disjunct
};

}  // namespace dartplan::encodings
