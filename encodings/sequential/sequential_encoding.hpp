#pragma once

#include <vector>

#include "../common/step_encoding.hpp"

namespace dartplan::encodings {

// One happening per step, one time per step, times non-decreasing: the simple baseline.
class SequentialEncoding : public StepEncoding {
 public:
  // A step is one happening.
  std::string no_plan_within(std::size_t steps) const override { return "of " + std::to_string(steps) + " happenings or fewer"; }
  static constexpr const char* kName = "sequential";
  static constexpr const char* kSummary = "one happening per step, one time per step (a baseline)";
  using StepEncoding::StepEncoding;

 protected:
  z3::expr occurrence_time(std::size_t k, const std::string& name) override;
  void exclude_within_step(std::size_t k, const std::vector<Occurrence>& occurrences, const StepTouches& touches) override;

 private:
  std::vector<z3::expr> step_times_;  // by step - 1
};

}  // namespace dartplan::encodings
