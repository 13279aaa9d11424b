#include "touches.hpp"

#include <algorithm>
#include <string>

#include "dartplan/encodings/encoding.hpp"

namespace dartplan::encodings {

using ground::Conjunction;
using ground::GroundAction;
using ground::Happening;
using ground::HappeningId;

std::vector<std::vector<AtomTouch>> atom_touches(const ground::GroundTask& task) {
  std::vector<std::vector<AtomTouch>> touches(task.happenings.size());
  auto touch = [&](HappeningId h, ground::AtomId a, std::uint8_t role) { touches[h.index()].push_back({a.value, role}); };
  auto reads = [&](HappeningId h, const Conjunction& c) {
    for (const ground::Literal& l : c.literals) touch(h, l.atom, kRead);
  };
  auto changes = [&](HappeningId h, const ground::EffectList& e) {
    for (const ground::AtomId a : e.adds) touch(h, a, kAdd);
    for (const ground::AtomId a : e.deletes) touch(h, a, kDelete);
  };
  for (const GroundAction& action : task.actions) {
    for (const HappeningId h : {action.start, action.end}) {
      const Happening& happening = task.happening(h);
      reads(h, happening.condition);
      reads(h, action.invariant);
      changes(h, happening.effects);
      for (const ground::ConditionalEffect& c : happening.conditional) {
        reads(h, c.at_start);
        reads(h, c.at_end);
        if (happening.kind == Happening::Kind::kEnd) reads(action.start, c.at_start);
        changes(h, c.effects);
      }
      if (!action.durative) break;
    }
  }
  for (std::vector<AtomTouch>& list : touches) {
    std::sort(list.begin(), list.end(), [](const AtomTouch& a, const AtomTouch& b) { return a.atom < b.atom; });
    std::vector<AtomTouch> merged;
    for (const AtomTouch& t : list) {
      if (!merged.empty() && merged.back().atom == t.atom) {
        merged.back().roles |= t.roles;
      } else {
        merged.push_back(t);
      }
    }
    list = std::move(merged);
  }
  return touches;
}

void require_expressible(const ground::GroundTask& task, bool conditional_effects_ok, const char* encodings) {
  const std::string by = std::string(" are not supported by ") + encodings + " yet";
  if (!task.timed_literals.empty()) throw UnsupportedTask("timed initial literals" + by);
  for (const Conjunction& goal : task.goal) {
    if (!goal.numeric.empty()) throw UnsupportedTask("numeric goal conditions" + by);
  }
  for (const GroundAction& action : task.actions) {
    if (!action.invariant.numeric.empty()) {
      throw UnsupportedTask("numeric conditions (in " + ground::action_name(task, action) + ")" + by);
    }
  }
  for (const Happening& h : task.happenings) {
    const std::string in = " (in " + ground::action_name(task, task.action(h.action)) + ")";
    bool numeric = !h.condition.numeric.empty() || !h.effects.numeric.empty();
    for (const ground::ConditionalEffect& c : h.conditional) {
      if (!conditional_effects_ok) throw UnsupportedTask("conditional effects" + in + by);
      numeric = numeric || !c.at_start.numeric.empty() || !c.at_end.numeric.empty() || !c.effects.numeric.empty();
      if (!c.over_all.empty()) throw UnsupportedTask("'over all' conditions of conditional effects" + in + by);
    }
    if (numeric) throw UnsupportedTask("numeric fluents" + in + by);
  }
}

}  // namespace dartplan::encodings
