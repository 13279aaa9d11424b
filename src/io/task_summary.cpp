#include "dartplan/io/task_summary.hpp"

#include <fmt/format.h>

#include "dartplan/io/pddl_printer.hpp"

namespace dartplan::io {

namespace {

std::size_t count_conjuncts(const pddl::Condition& condition) {
  if (condition.kind != pddl::Condition::Kind::kAnd) return 1;
  std::size_t count = 0;
  for (const pddl::Condition& child : condition.children) count += count_conjuncts(child);
  return count;
}

}  // namespace

TaskSummary summarize(const pddl::Domain& domain, const pddl::Problem& problem) {
  TaskSummary s;
  s.domain_name = domain.name;
  s.problem_name = problem.name;
  pddl::Requirements all = domain.requirements;
  for (const pddl::Requirement r : problem.requirements.declared) {
    if (!all.has(r)) all.declared.push_back(r);
  }
  for (const pddl::Requirement r : all.declared) s.requirements += (s.requirements.empty() ? "" : " ") + std::string(pddl::to_string(r));
  s.types = domain.types.size() - 1;
  s.constants = domain.constants.size();
  s.objects = problem.objects.size() - problem.num_constants;
  s.predicates = domain.predicates.size();
  s.functions = domain.functions.size();
  for (const pddl::Action& action : domain.actions) {
    (action.durative ? s.durative_actions : s.instantaneous_actions)++;
  }
  s.derived_rules = domain.derived.size();
  s.init_facts = problem.init_facts.size();
  s.init_values = problem.init_values.size();
  s.timed_literals = problem.timed_literals.size();
  s.goals = count_conjuncts(problem.goal);
  if (problem.metric) {
    const PddlPrinter printer(domain, problem.objects);
    s.metric = std::string(problem.metric->minimize ? "minimize " : "maximize ") +
               printer.numeric(problem.metric->expression);
  } else {
    s.metric = "none";
  }
  return s;
}

std::string format_summary(const TaskSummary& s) {
  std::string text;
  auto line = [&](const char* label, const std::string& value) { text += fmt::format("{:<14}{}\n", label, value); };
  line("domain", s.domain_name);
  line("problem", s.problem_name);
  line("requirements", s.requirements.empty() ? "none" : s.requirements);
  line("types", fmt::format("{}", s.types));
  line("objects", fmt::format("{} ({} domain constants)", s.objects + s.constants, s.constants));
  line("predicates", fmt::format("{}", s.predicates));
  line("functions", fmt::format("{}", s.functions));
  line("actions", fmt::format("{} durative, {} instantaneous, {} derived rules", s.durative_actions,
                              s.instantaneous_actions, s.derived_rules));
  line("init", fmt::format("{} facts, {} numeric values, {} timed literals", s.init_facts, s.init_values,
                           s.timed_literals));
  line("goal", fmt::format("{} conditions", s.goals));
  line("metric", s.metric);
  return text;
}

}  // namespace dartplan::io
