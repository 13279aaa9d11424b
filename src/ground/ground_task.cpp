#include "dartplan/ground/ground_task.hpp"

namespace dartplan::ground {

namespace {

std::string call_text(const GroundTask& task, const std::string& head, const std::vector<pddl::ObjectId>& args) {
  std::string text = "(" + head;
  for (const pddl::ObjectId o : args) text += " " + task.problem->objects[o.index()].name;
  return text + ")";
}

}  // namespace

void for_each_condition(const GroundTask& task, const std::function<void(const Conjunction&)>& visit) {
  for (const Happening& h : task.happenings) {
    visit(h.condition);
    for (const ConditionalEffect& e : h.conditional) {
      visit(e.at_start);
      visit(e.over_all);
      visit(e.at_end);
    }
  }
  for (const GroundAction& a : task.actions) visit(a.invariant);
  for (const Conjunction& g : task.goal) visit(g);
}

std::string atom_name(const GroundTask& task, const GroundAtom& atom) {
  return call_text(task, task.domain->predicates[atom.predicate.index()].name, atom.args);
}

std::string fluent_name(const GroundTask& task, const GroundFluent& fluent) {
  return call_text(task, task.domain->functions[fluent.function.index()].name, fluent.args);
}

std::string action_name(const GroundTask& task, const GroundAction& action) {
  return call_text(task, task.domain->actions[action.schema].name, action.args);
}

}  // namespace dartplan::ground
