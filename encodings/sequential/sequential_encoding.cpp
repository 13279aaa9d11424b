#include "sequential_encoding.hpp"

namespace dartplan::encodings {

z3::expr SequentialEncoding::occurrence_time(std::size_t k, const std::string& /*name*/) {
  if (step_times_.size() < k) {
    const z3::expr time = new_int("T_" + std::to_string(k));
    add(step_times_.empty() ? time >= 0 : time >= step_times_.back());
    step_times_.push_back(time);
  }
  return step_times_[k - 1];
}

void SequentialEncoding::exclude_within_step(std::size_t /*k*/, const std::vector<Occurrence>& occurrences,
                                             const StepTouches& /*touches*/) {
  if (occurrences.size() < 2) return;
  z3::expr_vector all(context_);
  for (const Occurrence& o : occurrences) all.push_back(o.x);
  add(z3::atmost(all, 1));
}

}  // namespace dartplan::encodings
