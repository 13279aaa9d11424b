#include "plan_output.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "dartplan/pddl/errors.hpp"

namespace dartplan::cli {

namespace {

// A time as a JSON number: the double nearest to its exact decimal.
double seconds(std::int64_t units) { return std::stod(units_text(units)); }

// The answer as JSON; without a plan, "plan" and "makespan" are null and "status" says why
// ("unsolvable" or "no plan").
nlohmann::json to_json(const ground::GroundTask& task, const solve::SolveResult& result) {
  const bool planned = result.outcome == solve::Outcome::kPlan;
  nlohmann::json plan = planned ? nlohmann::json::array() : nlohmann::json();
  for (const solve::TimedStep& step : planned ? result.plan.steps : std::vector<solve::TimedStep>{}) {
    nlohmann::json s{{"time", seconds(step.start)}, {"action", ground::action_name(task, task.action(step.action))}};
    if (task.action(step.action).durative) s["duration"] = seconds(step.duration);
    plan.push_back(std::move(s));
  }
  const char* status = planned                                             ? solve::to_string(result.status)
                       : result.outcome == solve::Outcome::kUnsolvable ? "unsolvable"
                                                                           : "no plan";
  return {{"plan", plan},
          {"makespan", planned ? nlohmann::json(seconds(result.plan.makespan)) : nlohmann::json()},
          {"status", status},
          {"lower_bound", result.lower_bound ? nlohmann::json(seconds(*result.lower_bound)) : nlohmann::json()},
          {"horizon", result.stats.horizon},
          {"found_by", planned && result.stats.horizon == 0 ? nlohmann::json(result.stats.found_by) : nlohmann::json()},
          {"proven_horizon", result.stats.proven_horizon},
          {"reason", result.reason},
          {"stats",
           {{"seconds", result.stats.seconds},
            {"checks", result.stats.checks},
            {"occurrences", result.stats.size.occurrences},
            {"bool_vars", result.stats.size.bool_vars},
            {"int_vars", result.stats.size.int_vars},
            {"assertions", result.stats.size.assertions}}}};
}

// The file can be created or overwritten: its folder exists and is writable, and it is not a
// folder or a read-only file itself.
void require_writable(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ignored;
  if (fs::is_directory(path, ignored)) throw pddl::FileError(path, "cannot write the plan: is a directory");
  const fs::path parent = fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
  const char* target = fs::exists(path, ignored) ? path.c_str() : parent.c_str();
  if (access(target, W_OK) != 0) {
    throw pddl::FileError(path, std::string("cannot write the plan: ") + std::strerror(errno));
  }
}

}  // namespace

PlanOutput::PlanOutput(bool json, std::optional<std::string> out) : json_(json), out_(std::move(out)) {
  if (out_) require_writable(*out_);
}

void PlanOutput::write_no_plan(const ground::GroundTask& task, const solve::SolveResult& result) const {
  if (!json_) return;
  const std::string text = to_json(task, result).dump(2) + "\n";
  if (!out_) {
    std::cout << text << std::flush;
    return;
  }
  std::ofstream out(*out_);
  out << text;
}

void PlanOutput::write(const ground::GroundTask& task, const solve::SolveResult& result) const {
  const std::string text = json_ ? to_json(task, result).dump(2) + "\n" : solve::plan_text(task, result.plan);
  if (!out_) {
    std::cout << text << std::flush;
    return;
  }
  std::ofstream out(*out_);
  out << text;
  out.flush();
  if (!out) throw pddl::FileError(*out_, std::string("cannot write the plan: ") + std::strerror(errno));
}

}  // namespace dartplan::cli
