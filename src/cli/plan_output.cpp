#include "plan_output.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "dartplan/pddl/errors.hpp"
#include "dartplan/railway/explanation.hpp"

namespace dartplan::cli {

std::string missing_facts_text(const solve::MissingFacts& missing) {
  std::vector<railway::FactNames> facts;
  for (const solve::NamedFact& f : missing.facts) facts.emplace_back(f.predicate, f.args);
  return railway::describe_missing_facts(facts) + (missing.minimal ? "" : " (not shown to be the fewest)");
}

namespace {

// A time as a JSON number: the double nearest to its exact decimal.
double seconds(std::int64_t units) { return std::stod(units_text(units)); }

// What an unsolvable answer rests on, and, where it is found, what is missing for a plan.
nlohmann::json proof_json(const solve::ProofSummary& proof) {
  nlohmann::json j{{"by", proof.by}};
  if (proof.by != "projection") return j;
  j["kept"] = proof.kept;
  j["set_aside"] = proof.set_aside;
  j["goals"] = proof.goals;
  j["states"] = proof.states;
  j["atoms"] = proof.atoms;
  j["actions"] = proof.actions;
  if (proof.missing) {
    nlohmann::json facts = nlohmann::json::array();
    for (const solve::NamedFact& f : proof.missing->facts) facts.push_back(f.text());
    j["missing_facts"] = facts;
    j["missing_facts_fewest"] = proof.missing->minimal;
    j["cause"] = missing_facts_text(*proof.missing);
  }
  return j;
}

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
  nlohmann::json j{{"plan", plan},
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
  if (result.proof) j["proof"] = proof_json(*result.proof);
  return j;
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

// Streamed improvements and the final answer may come from two threads.
std::mutex output_mutex;

// Replaces the file by a new one with `text`, renamed over it: a reader never sees half a plan.
void replace_file(const std::string& path, const std::string& text) {
  const std::string fresh = path + ".partial";
  {
    std::ofstream out(fresh);
    out << text;
    out.flush();
    if (!out) throw pddl::FileError(fresh, std::string("cannot write the plan: ") + std::strerror(errno));
  }
  if (std::rename(fresh.c_str(), path.c_str()) != 0) {
    throw pddl::FileError(path, std::string("cannot write the plan: ") + std::strerror(errno));
  }
}

}  // namespace

PlanOutput::PlanOutput(bool json, std::optional<std::string> out, bool anytime)
    : json_(json), out_(std::move(out)), anytime_(anytime) {
  if (out_) require_writable(*out_);
}

void PlanOutput::emit(const std::string& text, bool final) const {
  const std::lock_guard<std::mutex> lock(output_mutex);
  if (closed_) return;
  closed_ = final;
  if (!out_) {
    std::cout << text << std::flush;
  } else if (anytime_) {
    replace_file(*out_, text);
  } else {
    std::ofstream out(*out_);
    out << text;
    out.flush();
    if (!out) throw pddl::FileError(*out_, std::string("cannot write the plan: ") + std::strerror(errno));
  }
}

void PlanOutput::write_no_plan(const ground::GroundTask& task, const solve::SolveResult& result) const {
  if (!json_) {
    const std::lock_guard<std::mutex> lock(output_mutex);
    closed_ = true;  // in IPC format there is nothing to print
    return;
  }
  write_final_json(task, result);
}

void PlanOutput::write_abandoned(const std::string& why) const {
  if (!json_) return;
  nlohmann::json j{{"status", "no plan"}, {"reason", why}, {"plan", nullptr}, {"makespan", nullptr}};
  if (anytime_) j["event"] = "final";
  emit(anytime_ ? j.dump() + "\n" : j.dump(2) + "\n", true);
}

// The answer as one object: indented, or as the last of the --anytime lines.
void PlanOutput::write_final_json(const ground::GroundTask& task, const solve::SolveResult& result) const {
  nlohmann::json j = to_json(task, result);
  if (anytime_) j["event"] = "final";
  emit(anytime_ ? j.dump() + "\n" : j.dump(2) + "\n", true);
}

void PlanOutput::write(const ground::GroundTask& task, const solve::SolveResult& result) const {
  if (json_) {
    write_final_json(task, result);
    return;
  }
  const std::string plan = solve::plan_text(task, result.plan);
  emit(anytime_ && !out_ ? "; final: makespan " + units_text(result.plan.makespan) + "\n" + plan : plan, true);
}

void PlanOutput::write_improvement(const ground::GroundTask& task, const solve::TimedPlan& plan,
                                   const std::string& found_by, double seconds) const {
  if (!anytime_) return;
  const std::size_t n = ++improvements_;
  if (json_) {
    solve::SolveResult result;
    result.outcome = solve::Outcome::kPlan;
    result.plan = plan;
    nlohmann::json j = to_json(task, result);
    j["event"] = "improvement";
    j["found_by"] = found_by;
    j["status"] = "best found";
    j["seconds"] = seconds;
    j.erase("stats");
    j.erase("reason");
    emit(j.dump() + "\n", false);
    return;
  }
  const std::string text = solve::plan_text(task, plan);
  emit(out_ ? text
            : fmt::format("; improvement {}: makespan {} by {} at {:.2f} s\n{}\n", n, units_text(plan.makespan),
                          found_by, seconds, text),
       false);
}

}  // namespace dartplan::cli
