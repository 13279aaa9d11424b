#include "dartplan/railway/analysis.hpp"

#include <algorithm>
#include <stdexcept>

namespace dartplan::railway {

namespace {

// The problem's numeric values by function name and argument names.
class Values {
 public:
  Values(const pddl::Domain& domain, const pddl::Problem& problem) {
    for (const pddl::NumericInit& v : problem.init_values) {
      std::vector<std::string> key{domain.functions[v.fluent.function.index()].name};
      for (const pddl::Term& t : v.fluent.args) key.push_back(problem.objects[t.id].name);
      values_[key] = v.value.exact();
    }
  }
  Rational get(std::vector<std::string> key) const {
    const auto it = values_.find(key);
    if (it != values_.end()) return it->second;
    std::string name = "(";
    for (const std::string& k : key) name += (name.size() > 1 ? " " : "") + k;
    throw std::invalid_argument("the problem gives no value for " + name + ")");
  }
  Rational get_or(std::vector<std::string> key, Rational fallback) const {
    const auto it = values_.find(key);
    return it == values_.end() ? fallback : it->second;
  }

 private:
  std::map<std::vector<std::string>, Rational> values_;
};

struct Step {
  std::string action;
  std::vector<std::string> args;
  Rational start, duration;
  Rational end() const { return start + duration; }
};

}  // namespace

PlanAnalysis analyze_plan(const pddl::Domain& domain, const pddl::Problem& problem, const validate::Plan& plan) {
  const Values values(domain, problem);
  std::vector<Step> steps;
  for (const validate::PlanStep& s : plan.steps) {
    Step step{domain.actions[s.action].name, {}, s.time, s.duration.value_or(Rational(0))};
    for (const pddl::ObjectId o : s.args) step.args.push_back(problem.objects[o.index()].name);
    steps.push_back(std::move(step));
  }
  std::stable_sort(steps.begin(), steps.end(), [](const Step& a, const Step& b) { return a.start < b.start; });

  PlanAnalysis out;
  out.plan_length = steps.size();
  for (const Step& s : steps) {
    out.makespan = std::max(out.makespan, s.end());
    ++out.actions[s.action];
  }
  // A move's nominal and slowed traversal times at the speed it runs at.
  auto traversal = [&](const std::string& from, const std::string& to, const Rational& speed, bool slowed) {
    const Rational distance = values.get({"distance", from, to});
    const Rational slowdown = slowed ? values.get_or({"slowdown", from, to}, 0) : Rational(0);
    return distance / (speed * (Rational(1) - slowdown));
  };

  // Total delay: each arrival of a train at a track point, against the ideal schedule from the
  // plan's start (every train may leave at 0) at its own nominal speed, with its boarding stops.
  std::map<std::string, TrainDelay> by_train;
  std::map<std::string, Rational> ideal_clock;  // by train: nominal time of its moves and stops so far
  for (const Step& s : steps) {
    const bool own = s.action == "drive-train";
    const bool hauled = s.action == "drive-assisted-train";
    if (s.action == "board-passengers") {
      ideal_clock[s.args[0]] = ideal_clock[s.args[0]] + s.duration;
      continue;
    }
    if (!own && !hauled) continue;
    const std::string& train = s.args[own ? 0 : 1];
    const std::string& from = s.args[own ? 1 : 2];
    const std::string& to = s.args[own ? 2 : 3];
    const Rational train_speed = values.get({"train-speed", train});
    Rational& clock = ideal_clock[train];
    clock = clock + traversal(from, to, train_speed, false);
    TrainDelay& d = by_train[train];
    d.train = train;
    ++d.arrivals;
    // Printed durations are rounded to the plan's decimals, so an arrival can be a hair before
    // its exact ideal time: that is no delay, not a negative one.
    d.delay = d.delay + std::max(Rational(0), s.end() - clock);
    // Slowdown delay: what the slowdown adds to this move at the speed it runs at.
    const Rational speed = own ? train_speed : values.get({"engine-speed", s.args[0]});
    out.slowdown_delay = out.slowdown_delay + (traversal(from, to, speed, true) - traversal(from, to, speed, false));
  }
  for (auto& [train, d] : by_train) {
    out.total_delay = out.total_delay + d.delay;
    out.trains.push_back(d);
  }

  for (const Step& s : steps) {
    if (s.action == "resolve-train-blockage" || s.action == "clear-blocked-track") {
      out.blockage_delay = out.blockage_delay + s.duration;
    }
    // Engine failure delay: per rescue, the engine's drives that end by the attach, and the attach.
    if (s.action == "attach-engine") {
      const std::string& engine = s.args[0];
      Rational dispatch;
      for (const Step& e : steps) {
        const bool drive = e.action == "drive-engine" || e.action == "drive-engine-to-damaged-up-train" ||
                           e.action == "drive-engine-to-damaged-down-train";
        if (drive && e.args[0] == engine && e.end() <= s.start) dispatch = dispatch + e.duration;
      }
      out.engine_failure_delay = out.engine_failure_delay + dispatch + s.duration;
    }
  }
  return out;
}

}  // namespace dartplan::railway
