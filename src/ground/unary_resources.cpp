#include "dartplan/ground/unary_resources.hpp"

#include <algorithm>
#include <map>
#include <tuple>

namespace dartplan::ground {

bool AtomWriters::operator<(const AtomWriters& o) const { return std::tie(adders, deleters) < std::tie(o.adders, o.deleters); }

IdVector<AtomId, AtomWriters> atom_writers(const GroundTask& task) {
  IdVector<AtomId, AtomWriters> out(task.atoms.size());
  for (const HappeningId h : task.happenings.ids()) {
    const Happening& happening = task.happening(h);
    for (const AtomId a : happening.effects.adds) out[a].adders.push_back(h);
    for (const AtomId a : happening.effects.deletes) out[a].deleters.push_back(h);
    for (const ConditionalEffect& c : happening.conditional) {
      for (const AtomId a : c.effects.adds) out[a].irregular = true;
      for (const AtomId a : c.effects.deletes) out[a].irregular = true;
    }
  }
  for (const TimedInitialLiteral& til : task.timed_literals) out[til.literal.atom].irregular = true;
  for (AtomWriters& w : out) {
    for (auto* list : {&w.adders, &w.deleters}) {
      std::sort(list->begin(), list->end());
      list->erase(std::unique(list->begin(), list->end()), list->end());
    }
  }
  return out;
}

std::vector<UnaryResource> unary_resources(const GroundTask& task, const IdVector<AtomId, AtomWriters>& writers) {
  std::map<AtomWriters, std::vector<AtomId>> by_writers;
  for (const AtomId a : task.atoms.ids()) {
    if (!writers[a].irregular && !writers[a].deleters.empty()) by_writers[writers[a]].push_back(a);
  }
  auto needs_one = [](const Happening& start, const std::vector<AtomId>& atoms) {
    return std::any_of(start.condition.literals.begin(), start.condition.literals.end(), [&](const Literal& l) {
      return l.positive && std::find(atoms.begin(), atoms.end(), l.atom) != atoms.end();
    });
  };
  std::vector<UnaryResource> out;
  for (const auto& [w, atoms] : by_writers) {
    std::vector<ActionId> holders;
    std::vector<HappeningId> ends;
    bool unary = true;
    for (const HappeningId d : w.deleters) {
      const Happening& start = task.happening(d);
      const GroundAction& action = task.action(start.action);
      if (start.kind != Happening::Kind::kStart || !action.durative || !needs_one(start, atoms)) {
        unary = false;
        break;
      }
      holders.push_back(start.action);
      ends.push_back(action.end);
    }
    std::sort(ends.begin(), ends.end());
    std::sort(holders.begin(), holders.end());
    if (unary && ends == w.adders) out.push_back({atoms, std::move(holders)});
  }
  return out;
}

std::vector<AtomId> atoms_held_only_while_running(const GroundTask& task) {
  IdVector<AtomId, bool> initial(task.atoms.size(), false);
  for (const AtomId a : task.initial_atoms) initial[a] = true;
  std::vector<AtomId> held;
  for (const AtomId p : task.atoms.ids()) {
    if (initial[p] || task.atom_adders[p].empty()) continue;
    const bool only_while_running = std::all_of(task.atom_adders[p].begin(), task.atom_adders[p].end(), [&](HappeningId h) {
      const Happening& happening = task.happening(h);
      if (happening.kind != Happening::Kind::kStart) return false;
      const std::vector<AtomId>& deletes = task.happening(task.action(happening.action).end).effects.deletes;
      return std::find(deletes.begin(), deletes.end(), p) != deletes.end();
    });
    if (only_while_running) held.push_back(p);
  }
  return held;
}

}  // namespace dartplan::ground
