#pragma once

// The solve command's observer: progress lines on stderr, and the best validated plan reported
// so far, which is the answer if the planner cannot give one itself (a hard stop, a failure).

#include <chrono>
#include <functional>
#include <mutex>
#include <optional>

#include "dartplan/io/logger.hpp"
#include "dartplan/solve/solve_observer.hpp"

namespace dartplan::cli {

// Horizon 0: the plan came from the sequential search, not from an encoding's steps.
std::string steps_text(std::size_t horizon, const std::string& found_by);

class ProgressLog : public solve::SolveObserver {
 public:
  explicit ProgressLog(io::Logger& log) : log_(log), started_(std::chrono::steady_clock::now()) {}
  // Called with each plan that improves on the best so far (--anytime streams them).
  using Improvement = std::function<void(const solve::TimedPlan&, const std::string& found_by, double seconds)>;
  void on_improvement(Improvement improvement) { improvement_ = std::move(improvement); }
  // The shortest plan reported (validated, of the whole task: parts report to a quiet observer).
  std::optional<solve::SolveResult> best() const;

  void on_bound(std::int64_t lower_bound, const std::string& source) override;
  void on_start(std::optional<std::int64_t> lower_bound, std::size_t first_horizon) override;
  void on_encoded(std::size_t horizon, const encodings::EncodingSize& size, double seconds) override;
  void on_check(std::size_t horizon, std::optional<std::int64_t> bound, const std::string& result,
                const encodings::EncodingSize& size, double seconds) override;
  void on_search_capped(double seconds) override;
  void on_encoding_fallback(const std::string& encoding, const std::string& why) override;
  void on_probe(const std::string& encoding, double seconds, std::optional<std::int64_t> floor) override;
  void on_interchangeable(const std::vector<std::vector<std::string>>& classes) override;
  void on_parts(std::size_t parts) override;
  void on_part(std::size_t index, std::size_t parts, const solve::SolveResult& result) override;
  void on_plan(const solve::TimedPlan& plan, std::size_t horizon, const std::string& found_by) override;
  void on_neighbourhood(const std::string& neighbourhood, std::int64_t bound, const std::string& result,
                        double seconds) override;

 private:
  io::Logger& log_;
  mutable std::mutex mutex_;
  std::optional<std::int64_t> lower_bound_;
  std::optional<solve::SolveResult> best_;
  std::chrono::steady_clock::time_point started_;
  Improvement improvement_;
};

}  // namespace dartplan::cli
