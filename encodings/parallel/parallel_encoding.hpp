#pragma once

#include "../common/step_encoding.hpp"

namespace dartplan::encodings {

// Steps order only what interacts: every occurrence has its own time, and the occurrences of a
// step are pairwise non-interfering. See README.md beside this file.
class ParallelEncoding : public StepEncoding {
 public:
  static constexpr const char* kName = "parallel";
  static constexpr const char* kSummary = "steps of pairwise non-interfering happenings, each with its own time";
  using StepEncoding::StepEncoding;

 protected:
  z3::expr occurrence_time(std::size_t k, const std::string& name) override;
  void exclude_within_step(std::size_t k, const std::vector<Occurrence>& occurrences, const StepTouches& touches) override;
};

}  // namespace dartplan::encodings
