#include "dartplan/ground/task_features.hpp"

#include <algorithm>
#include <optional>

#include "dartplan/ground/unary_resources.hpp"
#include "dartplan/pddl/problem.hpp"

namespace dartplan::ground {

const char* to_string(TaskFeature feature) {
  switch (feature) {
    case TaskFeature::kDurationInequalities: return "duration inequalities";
    case TaskFeature::kTimedInitialLiterals: return "timed initial literals";
    case TaskFeature::kNumericFluents: return "numeric fluents";
    case TaskFeature::kConditionalEffects: return "conditional effects";
    case TaskFeature::kConditionalOverAll: return "'over all' conditions of conditional effects";
    case TaskFeature::kStateDurations: return "durations on fluents the plan changes";
    case TaskFeature::kRequiredConcurrency: return "required concurrency";
  }
  return "?";
}

const std::vector<TaskFeature>& all_task_features() {
  static const std::vector<TaskFeature> kAll{
      TaskFeature::kDurationInequalities, TaskFeature::kTimedInitialLiterals, TaskFeature::kNumericFluents,
      TaskFeature::kConditionalEffects,   TaskFeature::kConditionalOverAll,   TaskFeature::kStateDurations,
      TaskFeature::kRequiredConcurrency};
  return kAll;
}

const char* constructs_compiled_away() {
  return "typing, negative and disjunctive conditions, quantifiers, static numeric fluents";
}

namespace {

bool numeric(const Happening& h) {
  if (!h.condition.numeric.empty() || !h.effects.numeric.empty()) return true;
  return std::any_of(h.conditional.begin(), h.conditional.end(), [](const ConditionalEffect& c) {
    return !c.at_start.numeric.empty() || !c.over_all.numeric.empty() || !c.at_end.numeric.empty() ||
           !c.effects.numeric.empty();
  });
}

// ", file:line:col", or nothing where the location is not known.
std::string located(const pddl::SourceLoc& loc) {
  if (!loc.known()) return {};
  return ", " + loc.file->path + ":" + std::to_string(loc.line) + ":" + std::to_string(loc.col);
}

bool has_over_all(const pddl::Condition& c) {
  if (c.kind == pddl::Condition::Kind::kTimed && c.time == pddl::TimeSpec::kOverAll) return true;
  return std::any_of(c.children.begin(), c.children.end(), has_over_all);
}

// The first node of the schema's conditions and effects that uses the feature, as written.
const pddl::SourceLoc* first_effect(const pddl::Effect& e, TaskFeature feature) {
  const bool found = (feature == TaskFeature::kConditionalEffects && e.kind == pddl::Effect::Kind::kWhen) ||
                     (feature == TaskFeature::kConditionalOverAll && e.kind == pddl::Effect::Kind::kWhen &&
                      has_over_all(e.condition)) ||
                     (feature == TaskFeature::kNumericFluents && e.kind == pddl::Effect::Kind::kNumeric);
  if (found) return &e.loc;
  for (const pddl::Effect& child : e.children) {
    if (const pddl::SourceLoc* loc = first_effect(child, feature)) return loc;
  }
  return nullptr;
}

const pddl::SourceLoc* first_comparison(const pddl::Condition& c) {
  if (c.kind == pddl::Condition::Kind::kCompare) return &c.loc;
  for (const pddl::Condition& child : c.children) {
    if (const pddl::SourceLoc* loc = first_comparison(child)) return loc;
  }
  return nullptr;
}

// Whether the happening's conditions, or those of its conditional effects, need an atom true
// for which `wanted` holds.
template <class Pred>
bool needs_any(const Happening& h, const Pred& wanted) {
  auto in = [&](const Conjunction& c) {
    return std::any_of(c.literals.begin(), c.literals.end(), [&](const Literal& l) { return l.positive && wanted(l.atom); });
  };
  return in(h.condition) || std::any_of(h.conditional.begin(), h.conditional.end(), [&](const ConditionalEffect& c) {
           return in(c.at_start) || in(c.over_all) || in(c.at_end);
         });
}

// Where in the domain file the action's schema uses the feature: the construct itself where it
// can be found, else the schema (a numeric condition on a changing fluent may be in either).
std::string schema_location(const GroundTask& task, const GroundAction& action, TaskFeature feature) {
  if (task.domain == nullptr || action.schema >= task.domain->actions.size()) return {};
  const pddl::Action& schema = task.domain->actions[action.schema];
  const pddl::SourceLoc* loc = first_effect(schema.effect, feature);
  if (loc == nullptr && feature == TaskFeature::kNumericFluents) loc = first_comparison(schema.condition);
  if (loc == nullptr && feature == TaskFeature::kDurationInequalities && !schema.duration.empty()) {
    loc = &schema.duration.front().loc;
  }
  return located(loc != nullptr ? *loc : schema.loc);
}

}  // namespace

std::vector<FeatureUse> task_features(const GroundTask& task) {
  std::vector<std::optional<std::string>> first(all_task_features().size());
  auto note = [&](TaskFeature f, const auto& where) {
    std::optional<std::string>& slot = first[static_cast<std::size_t>(f)];
    if (!slot) slot = where();
  };
  const pddl::Problem* problem = task.problem;
  if (!task.timed_literals.empty()) {
    note(TaskFeature::kTimedInitialLiterals, [&] {
      const bool known = problem != nullptr && !problem->timed_literals.empty();
      return "the problem's timed literals" + (known ? located(problem->timed_literals.front().loc) : std::string());
    });
  }
  for (const Conjunction& goal : task.goal) {
    if (!goal.numeric.empty()) {
      note(TaskFeature::kNumericFluents, [&] {
        const pddl::SourceLoc* loc = problem != nullptr ? first_comparison(problem->goal) : nullptr;
        return "the goal" + (loc != nullptr ? located(*loc) : std::string());
      });
    }
  }
  // Atoms that only hold while the action giving them runs, needed by some other action: that
  // one must run within the first (lighting a match to mend a fuse by).
  IdVector<AtomId, std::vector<ActionId>> held_by(task.atoms.size());
  for (const AtomId p : atoms_held_only_while_running(task)) {
    for (const HappeningId h : task.atom_adders[p]) held_by[p].push_back(task.happening(h).action);
  }
  auto needs_another_running = [&](const GroundAction& action, ActionId self) {
    auto needs = [&](AtomId p) {
      return std::any_of(held_by[p].begin(), held_by[p].end(), [&](ActionId holder) { return holder != self; });
    };
    for (const Literal& l : action.invariant.literals) {
      if (l.positive && needs(l.atom)) return true;
    }
    return needs_any(task.happening(action.start), needs) || needs_any(task.happening(action.end), needs);
  };
  for (const ActionId self : task.actions.ids()) {
    const GroundAction& action = task.action(self);
    // "(mend f1), domain.pddl:12:5".
    const auto use = [&](TaskFeature feature) {
      note(feature, [&] { return action_name(task, action) + schema_location(task, action, feature); });
    };
    if (!action.invariant.numeric.empty()) use(TaskFeature::kNumericFluents);
    if (action.durative && action.duration.by_state.empty() && !action.duration.fixed()) {
      use(TaskFeature::kDurationInequalities);
    }
    if (needs_another_running(action, self)) use(TaskFeature::kRequiredConcurrency);
    if (action.duration.depends_on_state()) {
      note(TaskFeature::kStateDurations, [&] { return action_name(task, action) + located(action.duration.by_state.front().loc); });
    }
    for (const HappeningId id : {action.start, action.end}) {
      const Happening& h = task.happening(id);
      if (numeric(h)) use(TaskFeature::kNumericFluents);
      if (!h.conditional.empty()) use(TaskFeature::kConditionalEffects);
      for (const ConditionalEffect& c : h.conditional) {
        if (!c.over_all.empty()) use(TaskFeature::kConditionalOverAll);
      }
    }
  }
  std::vector<FeatureUse> out;
  for (std::size_t f = 0; f < first.size(); ++f) {
    if (first[f]) out.push_back({all_task_features()[f], *first[f]});
  }
  return out;
}

}  // namespace dartplan::ground
