#include "progress_log.hpp"

#include <fmt/format.h>

namespace dartplan::cli {

std::string steps_text(std::size_t horizon, const std::string& found_by) {
  return horizon == 0 ? "by " + (found_by.empty() ? std::string("search") : found_by) : fmt::format("{} steps", horizon);
}

std::optional<solve::SolveResult> ProgressLog::best() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  std::optional<solve::SolveResult> out = best_;
  if (out) out->lower_bound = lower_bound_;  // the search's plan comes before the bound is reported
  return out;
}

void ProgressLog::on_bound(std::int64_t lower_bound, const std::string& source) {
  {
    // Kept from here, not only from the solver's start: where the limit strikes before that
    // (the searches ran long on a large network), the printed plan still carries its bound.
    const std::lock_guard<std::mutex> lock(mutex_);
    lower_bound_ = lower_bound;
  }
  log_.info(fmt::format("lower bound {} ({})", units_text(lower_bound), source));
}

void ProgressLog::on_start(std::optional<std::int64_t> lower_bound, std::size_t first_horizon) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    lower_bound_ = lower_bound;
  }
  log_.info(fmt::format("makespan lower bound {}, first horizon {}", lower_bound ? units_text(*lower_bound) : "none",
                        first_horizon));
}

void ProgressLog::on_encoded(std::size_t horizon, const encodings::EncodingSize& size, double /*seconds*/) {
  log_.info(fmt::format("horizon {} encoded: {} occurrences, {} bool + {} int variables, {} assertions", horizon,
                        size.occurrences, size.bool_vars, size.int_vars, size.assertions));
}

void ProgressLog::on_check(std::size_t horizon, std::optional<std::int64_t> bound, const std::string& result,
                           const encodings::EncodingSize& /*size*/, double /*seconds*/) {
  log_.info(fmt::format("horizon {}{}: {}", horizon, bound ? ", makespan <= " + units_text(*bound) : "", result));
}

void ProgressLog::on_search_capped(double seconds) {
  // `seconds` is when they stopped (the planner's clock), not the cap itself.
  log_.info(fmt::format("the searches stopped at their time cap, {:.1f} s into the run, before spending their work "
                        "budget: on a faster machine they may find other plans", seconds));
}

void ProgressLog::on_encoding_fallback(const std::string& encoding, const std::string& why) {
  log_.info(fmt::format("encoding {} ({})", encoding, why));
}

void ProgressLog::on_probe(const std::string& encoding, double seconds, std::optional<std::int64_t> floor) {
  log_.info(fmt::format("the whole task's first horizon in the {} encoding{}, for at most {:.1f} s", encoding,
                        floor ? ", again from the better plan (none below " + units_text(*floor) + ")" : "", seconds));
}

void ProgressLog::on_interchangeable(const std::vector<std::vector<std::string>>& classes) {
  std::vector<std::string> shown;
  for (const auto& members : classes) {
    const std::size_t listed = std::min<std::size_t>(members.size(), 4);
    std::string text = fmt::format("{}", fmt::join(members.begin(), members.begin() + static_cast<std::ptrdiff_t>(listed), " "));
    if (listed < members.size()) text += fmt::format(" ... ({} in all)", members.size());
    shown.push_back(text);
  }
  log_.info(fmt::format("interchangeable objects, used in order: {}", fmt::join(shown, "; ")));
}

void ProgressLog::on_parts(std::size_t parts) { log_.info(fmt::format("the task splits into {} independent parts", parts)); }

void ProgressLog::on_part(std::size_t index, std::size_t parts, const solve::SolveResult& result) {
  log_.info(fmt::format("part {}/{}: makespan {} ({}), {} actions, {}, {} checks", index + 1, parts,
                        units_text(result.plan.makespan), solve::to_string(result.status), result.plan.steps.size(),
                        steps_text(result.stats.horizon, result.stats.found_by), result.stats.checks));
}

void ProgressLog::on_neighbourhood(const std::string& neighbourhood, std::int64_t bound, const std::string& result,
                                   double /*seconds*/) {
  log_.info(fmt::format("neighbourhood {{{}}}, makespan <= {}: {}", neighbourhood, units_text(bound), result));
}

void ProgressLog::on_plan(const solve::TimedPlan& plan, std::size_t horizon, const std::string& found_by) {
  log_.info(fmt::format("plan with makespan {} ({} actions, {}), validated", units_text(plan.makespan),
                        plan.steps.size(), steps_text(horizon, found_by)));
  const std::lock_guard<std::mutex> lock(mutex_);
  // The sequential search's plan comes first and the solver's first one may be longer. A
  // solver's plan as short as the best so far is the answer at the end (Incumbent::finish), so it
  // is streamed too: the last plan streamed is the one printed last.
  if (best_ && (best_->plan.makespan < plan.makespan || (best_->plan.makespan == plan.makespan && horizon == 0))) return;
  best_ = solve::SolveResult{};
  best_->outcome = solve::Outcome::kPlan;
  best_->plan = plan;
  best_->stats.horizon = horizon;
  best_->stats.found_by = found_by;
  best_->reason = "the last plan reported";
  if (improvement_) {
    improvement_(plan, horizon == 0 ? found_by : fmt::format("the solver at {} steps", horizon),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count());
  }
}

}  // namespace dartplan::cli
