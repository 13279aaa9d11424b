#pragma once

#include "../common/step_encoding.hpp"

namespace dartplan::encodings {

// Steps order only what interacts: every occurrence has its own time, and the occurrences of a
// step are pairwise non-interfering. See README.md beside this file.
class ParallelEncoding : public StepEncoding {
 public:
  using StepEncoding::StepEncoding;
  std::string name() const override { return "parallel"; }

 protected:
  z3::expr occurrence_time(std::size_t k, ground::HappeningId h) override;
  void exclude_within_step(std::size_t k, const std::vector<Occurrence>& occurrences,
                           const std::vector<std::uint32_t>& touched,
                           const std::vector<std::vector<Touch>>& touches) override;
};

}  // namespace dartplan::encodings
