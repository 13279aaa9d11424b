#include "dartplan/ground/grounder.hpp"

#include <chrono>

#include "dartplan/ground/normalizer.hpp"
#include "dartplan/core/resource_usage.hpp"
#include "reachability.hpp"
#include "static_info.hpp"
#include "task_builder.hpp"

namespace dartplan::ground {

namespace {

// Times a phase and records the process's peak memory during it.
class PhaseTimer {
 public:
  PhaseTimer(GroundingStats& stats, const char* name) : stats_(stats), name_(name) { reset_peak_memory(); }
  ~PhaseTimer() {
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start_;
    stats_.phases.push_back({name_, elapsed.count(), peak_memory_bytes()});
  }
  PhaseTimer(const PhaseTimer&) = delete;
  PhaseTimer& operator=(const PhaseTimer&) = delete;

 private:
  GroundingStats& stats_;
  const char* name_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace

GroundTask ground(const pddl::Domain& domain, const pddl::Problem& problem, GroundingStats* stats_out) {
  GroundingStats stats;
  std::vector<NormalAction> variants;
  std::vector<NormalConjunction> goal;
  {
    const PhaseTimer timer(stats, "normalise");
    const Normalizer normalizer(domain, problem);
    for (std::uint32_t a = 0; a < domain.actions.size(); ++a) {
      for (NormalAction& variant : normalizer.normalize_action(a)) variants.push_back(std::move(variant));
    }
    goal = normalizer.normalize_goal();
  }
  stats.schemas = domain.actions.size();
  stats.variants = variants.size();

  std::optional<StaticInfo> statics;
  {
    const PhaseTimer timer(stats, "static analysis");
    statics.emplace(domain, problem, variants);
  }
  stats.static_predicates = statics->num_static_predicates();
  stats.static_functions = statics->num_static_functions();
  stats.static_facts_folded = statics->facts().size();

  ReachabilityGrounder fixpoint(domain, problem, variants, *statics);
  {
    const PhaseTimer timer(stats, "reachability");
    fixpoint.run();
  }
  stats.relaxed_layers = fixpoint.num_layers();
  stats.warnings = fixpoint.warnings();

  GroundTask task;
  {
    const PhaseTimer timer(stats, "happenings");
    task = TaskBuilder(domain, problem, fixpoint).build(goal, stats);
  }
  if (stats_out != nullptr) *stats_out = std::move(stats);
  return task;
}

}  // namespace dartplan::ground
