#pragma once

#include <cstddef>
#include <string>

#include "dartplan/pddl/domain.hpp"
#include "dartplan/pddl/problem.hpp"

namespace dartplan::io {

// The counts `dartplan check` prints for a domain and problem.
struct TaskSummary {
  std::string domain_name;
  std::string problem_name;
  std::string requirements;  // space-separated flags of domain and problem
  std::size_t types = 0;     // declared, without `object`
  std::size_t constants = 0;
  std::size_t objects = 0;   // problem objects, without the domain's constants
  std::size_t predicates = 0;
  std::size_t functions = 0;
  std::size_t durative_actions = 0;
  std::size_t instantaneous_actions = 0;
  std::size_t derived_rules = 0;
  std::size_t init_facts = 0;
  std::size_t init_values = 0;
  std::size_t timed_literals = 0;
  std::size_t goals = 0;     // conjuncts of the goal, nested `and`s flattened
  std::string metric;        // e.g. "minimize (total-time)", or "none"
};

TaskSummary summarize(const pddl::Domain& domain, const pddl::Problem& problem);

// One screen of text, one "label  value" line per item.
std::string format_summary(const TaskSummary& summary);

}  // namespace dartplan::io
