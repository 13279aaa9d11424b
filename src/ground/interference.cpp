#include "dartplan/ground/interference.hpp"

#include <algorithm>

namespace dartplan::ground {

IdVector<HappeningId, std::vector<AtomTouch>> atom_touches(const GroundTask& task) {
  IdVector<HappeningId, std::vector<AtomTouch>> touches(task.happenings.size());
  auto touch = [&](HappeningId h, AtomId a, std::uint8_t role) { touches[h].push_back({a, role}); };
  auto reads = [&](HappeningId h, const Conjunction& c) {
    for (const Literal& l : c.literals) touch(h, l.atom, kRead);
    for (const AtomId a : c.also_read) touch(h, a, kRead);
  };
  auto changes = [&](HappeningId h, const EffectList& e) {
    for (const AtomId a : e.adds) touch(h, a, kAdd);
    for (const AtomId a : e.deletes) touch(h, a, kDelete);
  };
  for (const GroundAction& action : task.actions) {
    for (const HappeningId h : {action.start, action.end}) {
      const Happening& happening = task.happening(h);
      reads(h, happening.condition);
      reads(h, action.invariant);
      changes(h, happening.effects);
      for (const ConditionalEffect& c : happening.conditional) {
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

}  // namespace dartplan::ground
