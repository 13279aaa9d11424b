#include "neighbourhoods.hpp"

#include <algorithm>
#include <map>

#include "dartplan/ground/interference.hpp"

namespace dartplan::solve {

Neighbourhoods::Neighbourhoods(const ground::GroundTask& task) : task_(task) {
  if (task.goal.size() != 1) return;
  std::optional<search::ObjectGroup> without_object;
  for (search::ObjectGroup& g : search::goal_groups(task, task.goal.front())) {
    if (!g.object) {
      without_object = std::move(g);
      continue;
    }
    objects_.push_back(*g.object);
    goal_groups_.push_back(std::move(g));
  }
  if (objects_.size() < 2) {
    objects_.clear();
    goal_groups_.clear();
    return;
  }
  if (without_object) goal_groups_.push_back(std::move(*without_object));
  group_of_object_.assign(task.problem->objects.size(), std::nullopt);
  for (std::size_t g = 0; g < objects_.size(); ++g) group_of_object_[objects_[g].index()] = g;
}

std::optional<std::size_t> Neighbourhoods::group_of(ground::ActionId action) const {
  for (const pddl::ObjectId o : task_.action(action).args) {
    if (group_of_object_[o.index()]) return group_of_object_[o.index()];
  }
  return std::nullopt;
}

bool Neighbourhoods::usable(ground::ActionId action, const std::set<std::size_t>& neighbourhood) const {
  const std::optional<std::size_t> g = group_of(action);
  return !g || neighbourhood.count(*g) != 0;
}

std::vector<std::optional<std::size_t>> Neighbourhoods::owners(const TimedPlan& plan) const {
  std::vector<std::optional<std::size_t>> owner(plan.steps.size());
  for (std::size_t i = 0; i < plan.steps.size(); ++i) owner[i] = group_of(plan.steps[i].action);
  auto reads_any = [&](const ground::GroundAction& reader, const std::set<ground::AtomId>& atoms) {
    auto reads = [&](const ground::Conjunction& c) {
      return std::any_of(c.literals.begin(), c.literals.end(), [&](const ground::Literal& l) { return atoms.count(l.atom) != 0; });
    };
    return reads(task_.happening(reader.start).condition) || reads(reader.invariant) || reads(task_.happening(reader.end).condition);
  };
  // A shared step belongs to the group whose step is the first after it to read what it adds,
  // while that still holds: a value another step overwrites before any group reads it served
  // only the step that read it there, a shared one (a turnout thrown back), whose owner it then
  // shares. Read past the overwrite, a point thrown one way, back and again went to the train
  // that read the third throw, and replanning that train alone left the second throw without
  // what it needed (6 x 6 route, seed 1: a train that could not be repaired at all). Later
  // shared steps first, so that the owner of a shared reader is known.
  for (std::size_t i = plan.steps.size(); i-- > 0;) {
    if (owner[i]) continue;
    const ground::GroundAction& action = task_.action(plan.steps[i].action);
    std::set<ground::AtomId> live;
    for (const ground::HappeningId h : {action.start, action.end}) {
      for (const ground::AtomId a : task_.happening(h).effects.adds) live.insert(a);
    }
    for (std::size_t j = i + 1; j < plan.steps.size() && !owner[i] && !live.empty(); ++j) {
      const ground::GroundAction& reader = task_.action(plan.steps[j].action);
      if (reads_any(reader, live)) {
        if (const std::optional<std::size_t> g = group_of(plan.steps[j].action)) {
          owner[i] = g;
        } else if (owner[j]) {
          owner[i] = owner[j];
        }
      }
      for (const ground::HappeningId h : {reader.start, reader.end}) {
        for (const ground::AtomId a : task_.happening(h).effects.deletes) live.erase(a);
      }
    }
  }
  return owner;
}

std::vector<std::size_t> Neighbourhoods::holding_up(const TimedPlan& plan, const std::vector<std::optional<std::size_t>>& owner,
                                                    std::size_t group) const {
  // Every happening of the plan by atom it touches: (time, step, roles), by time.
  struct Event {
    std::int64_t time;
    std::size_t step;
    std::uint8_t roles;
  };
  std::map<ground::AtomId, std::vector<Event>> events;
  std::vector<std::vector<ground::AtomTouch>> start_touches(plan.steps.size());
  std::optional<std::size_t> from;
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const TimedStep& step = plan.steps[i];
    ground::ActionTouches touches = ground::atom_touches_of(task_, step.action);
    for (const ground::AtomTouch& t : touches.start) events[t.atom].push_back({step.start, i, t.roles});
    for (const ground::AtomTouch& t : touches.end) events[t.atom].push_back({step.start + step.duration, i, t.roles});
    start_touches[i] = std::move(touches.start);
    if (owner[i] == group && (!from || step.start + step.duration > plan.steps[*from].start + plan.steps[*from].duration)) from = i;
  }
  for (auto& [atom, list] : events) {
    std::stable_sort(list.begin(), list.end(), [](const Event& a, const Event& b) { return a.time < b.time; });
  }
  std::vector<std::size_t> held_by;
  std::vector<bool> met(objects_.size(), false);
  met[group] = true;
  // Each step met starts earlier than the one before it: the walk ends.
  while (from) {
    const std::int64_t start = plan.steps[*from].start;
    std::optional<Event> latest;
    for (const ground::AtomTouch& t : start_touches[*from]) {
      const std::vector<Event>& list = events[t.atom];
      auto it = std::lower_bound(list.begin(), list.end(), start, [](const Event& e, std::int64_t time) { return e.time < time; });
      while (it != list.begin()) {
        --it;
        if (latest && it->time <= latest->time) break;
        if (it->step != *from && ground::touches_interfere(t.roles, it->roles)) {
          latest = *it;
          break;
        }
      }
    }
    from.reset();
    if (!latest) break;
    from = latest->step;
    if (const std::optional<std::size_t> g = owner[latest->step]; g && !met[*g]) {
      met[*g] = true;
      held_by.push_back(*g);
    }
  }
  return held_by;
}

std::set<std::size_t> Neighbourhoods::choose(const TimedPlan& plan, std::size_t size, std::mt19937_64& random) const {
  const std::vector<std::optional<std::size_t>> owner = owners(plan);
  // The groups that finish last: one of them, at random.
  std::vector<std::size_t> last;
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    if (owner[i] && plan.steps[i].start + plan.steps[i].duration == plan.makespan) last.push_back(*owner[i]);
  }
  std::set<std::size_t> chosen;
  std::optional<std::size_t> critical;
  if (!last.empty()) critical = last[random() % last.size()];
  // Half the time the neighbourhood holds a group that ends last; else one that shares atoms
  // with it (which may make room for it).
  if (critical && random() % 2 == 0) chosen.insert(*critical);
  // Half the time the others are drawn among the groups that held it up (holding_up); the
  // weighting by shared atoms below fills what those leave.
  if (critical && random() % 2 == 0) {
    std::vector<std::size_t> held_by = holding_up(plan, owner, *critical);
    while (chosen.size() < std::min(size, objects_.size()) && !held_by.empty()) {
      const std::size_t pick = random() % held_by.size();
      chosen.insert(held_by[pick]);
      held_by.erase(held_by.begin() + static_cast<std::ptrdiff_t>(pick));
    }
  }
  // Others weighted by how many atoms they touch that the chosen touch.
  std::vector<std::set<ground::AtomId>> touched(objects_.size());
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    if (!owner[i]) continue;
    const ground::GroundAction& action = task_.action(plan.steps[i].action);
    for (const ground::HappeningId h : {action.start, action.end}) {
      for (const ground::Literal& l : task_.happening(h).condition.literals) touched[*owner[i]].insert(l.atom);
      for (const ground::AtomId a : task_.happening(h).effects.adds) touched[*owner[i]].insert(a);
      for (const ground::AtomId a : task_.happening(h).effects.deletes) touched[*owner[i]].insert(a);
    }
  }
  while (chosen.size() < std::min(size, objects_.size())) {
    std::vector<std::pair<std::size_t, std::size_t>> weights;  // (group, shared atoms + 1)
    std::size_t total = 0;
    std::set<std::size_t> near = chosen;
    if (near.empty() && critical) near.insert(*critical);
    for (std::size_t g = 0; g < objects_.size(); ++g) {
      if (chosen.count(g) != 0 || (chosen.empty() && critical && g == *critical)) continue;
      std::size_t shared = 1;
      for (const std::size_t c : near) {
        for (const ground::AtomId a : touched[g]) shared += touched[c].count(a);
      }
      weights.emplace_back(g, shared);
      total += shared;
    }
    std::size_t pick = random() % total;
    for (const auto& [g, w] : weights) {
      if (pick < w) {
        chosen.insert(g);
        break;
      }
      pick -= w;
    }
  }
  return chosen;
}

}  // namespace dartplan::solve
