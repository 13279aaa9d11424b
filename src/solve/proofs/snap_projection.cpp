#include "snap_projection.hpp"

#include <algorithm>
#include <set>
#include <unordered_map>
#include <unordered_set>

namespace dartplan::solve::proofs {

using ground::ActionId;
using ground::AtomId;
using ground::Happening;
using ground::HappeningId;
using Kind = ground::Happening::Kind;

// What the relaxation needs to know about the whole task, before choosing what to drop.
class TaskFacts {
 public:
  explicit TaskFacts(const ground::GroundTask& task) : task_(task), read_negatively_(task.atoms.size(), false),
                                                       initially_(task.atoms.size(), false) {
    for (const AtomId a : task.initial_atoms) initially_[a] = true;
    ground::for_each_condition(task, [&](const ground::Conjunction& c) {
      for (const ground::Literal& l : c.literals) {
        if (!l.positive) read_negatively_[l.atom] = true;
      }
    });
  }

  const ground::GroundTask& task() const { return task_; }
  bool positive_only(AtomId a) const { return !read_negatively_[a]; }
  bool initially(AtomId a) const { return initially_[a]; }

  // What a snap needs true in the state before it: its conditions, and an end also its
  // action's invariant (which held until then).
  bool requires_true(HappeningId h, AtomId a) const {
    const Happening& happening = task_.happening(h);
    auto in = [&](const ground::Conjunction& c) {
      return std::any_of(c.literals.begin(), c.literals.end(), [&](const ground::Literal& l) { return l.positive && l.atom == a; });
    };
    if (in(happening.condition)) return true;
    return happening.kind == Kind::kEnd && in(task_.action(happening.action).invariant);
  }
  bool deletes(HappeningId h, AtomId a) const { return has(task_.atom_deleters[a], h); }
  bool adds(HappeningId h, AtomId a) const { return has(task_.atom_adders[a], h); }

  // Atoms written by exactly the same happenings in the same way, equal at the start: always
  // equal (a segment's two directions).
  bool always_equal(AtomId a, AtomId b) const {
    if (initially(a) != initially(b)) return false;
    const auto same = [](std::span<const HappeningId> x, std::span<const HappeningId> y) {
      return std::equal(x.begin(), x.end(), y.begin(), y.end());
    };
    if (!same(task_.atom_adders[a], task_.atom_adders[b]) || !same(task_.atom_deleters[a], task_.atom_deleters[b])) return false;
    for (const HappeningId h : task_.atom_adders[a]) {
      if (!task_.happening(h).conditional.empty()) return false;
    }
    for (const HappeningId h : task_.atom_deleters[a]) {
      if (!task_.happening(h).conditional.empty()) return false;
    }
    return true;
  }
  // `h` needs `a`, or an atom always equal to it, true.
  bool requires_class(HappeningId h, AtomId a) const {
    if (requires_true(h, a)) return true;
    const Happening& happening = task_.happening(h);
    for (const ground::Literal& l : happening.condition.literals) {
      if (l.positive && l.atom != a && always_equal(l.atom, a)) return true;
    }
    return false;
  }

 private:
  static bool has(std::span<const HappeningId> s, HappeningId h) { return std::binary_search(s.begin(), s.end(), h); }

  const ground::GroundTask& task_;
  IdVector<AtomId, bool> read_negatively_;
  IdVector<AtomId, bool> initially_;
};

namespace {

// The atoms a happening may add or delete, conditional effects included.
std::vector<AtomId> all_adds(const Happening& h) {
  std::vector<AtomId> out = h.effects.adds;
  for (const ground::ConditionalEffect& e : h.conditional) out.insert(out.end(), e.effects.adds.begin(), e.effects.adds.end());
  return out;
}
std::vector<AtomId> all_deletes(const Happening& h) {
  std::vector<AtomId> out = h.effects.deletes;
  for (const ground::ConditionalEffect& e : h.conditional) {
    out.insert(out.end(), e.effects.deletes.begin(), e.effects.deletes.end());
  }
  return out;
}

// What a dropped action's add of a kept atom can be accounted for by, if anything.
class ReleaseCheck {
 public:
  ReleaseCheck(const TaskFacts& facts, const IdVector<AtomId, bool>& atom_dropped, const IdVector<ActionId, bool>& action_dropped)
      : facts_(facts), task_(facts.task()), atom_dropped_(atom_dropped), action_dropped_(action_dropped) {}

  // Whether the atom may be true from the start, and what that rests on.
  struct Verdict {
    enum class Why { kNotAccounted, kNeverDeleted, kToken, kPlace };
    Why why = Why::kNotAccounted;
    bool true_initially = false;
    std::size_t group = 0;  // for a token or a place: into groups()
    std::vector<AtomId> stand_in_atoms;
    std::vector<ActionId> stand_in_running;
    bool accounted() const { return why != Why::kNotAccounted; }
  };

  const Verdict& check(AtomId a) {
    if (const auto it = verdicts_.find(a.index()); it != verdicts_.end()) return it->second;
    Verdict v;
    if (facts_.positive_only(a)) {
      if (never_deleted_by_kept(a)) {
        v.why = Verdict::Why::kNeverDeleted;
        v.true_initially = true;
      } else if (is_token(a)) {
        v.why = Verdict::Why::kToken;
        v.true_initially = facts_.initially(a);
        record_token(a, v);
      } else if (const std::optional<bool> place = place_in_group(a, &v)) {
        v.why = Verdict::Why::kPlace;
        v.true_initially = *place;
      }
    }
    return verdicts_.emplace(a.index(), std::move(v)).first->second;
  }

  bool checked(AtomId a) const { return verdicts_.count(a.index()) != 0; }
  const std::vector<ExclusiveGroup>& groups() const { return groups_; }
  const std::vector<std::pair<AtomId, AtomId>>& always_equal() const { return always_equal_; }

 private:
  bool kept(HappeningId h) const { return !action_dropped_[task_.happening(h).action]; }

  bool never_deleted_by_kept(AtomId a) const {
    const auto deleters = task_.atom_deleters[a];
    return std::none_of(deleters.begin(), deleters.end(), [&](HappeningId h) { return kept(h); });
  }

  // Taken at a start that needs it, given back only at the ends of the actions that took it.
  bool is_token(AtomId a) const {
    for (const HappeningId h : task_.atom_deleters[a]) {
      if (!facts_.requires_class(h, a)) return false;
    }
    for (const HappeningId h : task_.atom_adders[a]) {
      const Happening& end = task_.happening(h);
      if (end.kind != Kind::kEnd) return false;
      const HappeningId start = task_.action(end.action).start;
      if (!facts_.deletes(start, a) || !facts_.requires_class(start, a)) return false;
    }
    return true;
  }

  // A token's group: it and its takers running. The dropped takers count as it.
  void record_token(AtomId a, Verdict& v) {
    ExclusiveGroup group{{a}, {}};
    for (const HappeningId h : task_.atom_adders[a]) {
      const ActionId taker = task_.happening(h).action;
      group.running.push_back(taker);
      if (action_dropped_[taker]) v.stand_in_running.push_back(taker);
    }
    for (const HappeningId h : task_.atom_deleters[a]) {
      if (facts_.requires_true(h, a)) continue;
      for (const ground::Literal& l : task_.happening(h).condition.literals) {
        if (l.positive && l.atom != a && facts_.always_equal(l.atom, a)) {
          always_equal_.emplace_back(a, l.atom);
          break;
        }
      }
    }
    v.group = groups_.size();
    groups_.push_back(std::move(group));
  }

  // The group of atoms at most one of which holds, with `place` in it, grown from the members a
  // snap that adds one needs and deletes (leaving out what the same action gives back at its
  // end: a token, not a member). nullopt if there is none, or the dropped actions do more than
  // move it between the place and their own members. Otherwise whether the place is true from
  // the start (it or a dropped member holds initially).
  std::optional<bool> place_in_group(AtomId place, Verdict* verdict) {
    std::vector<AtomId> group{place};
    std::unordered_set<std::size_t> in{place.index()};
    bool some_initially = facts_.initially(place);
    for (std::size_t next = 0; next < group.size(); ++next) {
      for (const HappeningId h : task_.atom_adders[group[next]]) {
        const std::vector<AtomId> needed_deleted = needed_and_deleted(h);
        if (std::any_of(needed_deleted.begin(), needed_deleted.end(), [&](AtomId d) { return in.count(d.index()) != 0; })) continue;
        std::vector<AtomId> candidates;
        for (const AtomId d : needed_deleted) {
          if (some_initially && facts_.initially(d)) continue;
          candidates.push_back(d);
        }
        if (candidates.size() != 1) return std::nullopt;
        if (group.size() > 4096) return std::nullopt;
        group.push_back(candidates.front());
        in.insert(candidates.front().index());
        some_initially = some_initially || facts_.initially(candidates.front());
      }
    }
    std::size_t initially = 0;
    bool place_initially = false;
    for (const AtomId g : group) {
      if (!facts_.initially(g)) continue;
      ++initially;
      place_initially = g == place || atom_dropped_[g];
    }
    if (initially > 1) return std::nullopt;
    // At most one holds: whatever adds a member needs and deletes one, and adds no other.
    for (const AtomId g : group) {
      for (const HappeningId h : task_.atom_adders[g]) {
        const Happening& happening = task_.happening(h);
        if (!happening.conditional.empty()) return std::nullopt;
        const std::vector<AtomId> needed_deleted = needed_and_deleted(h);
        if (std::none_of(needed_deleted.begin(), needed_deleted.end(), [&](AtomId d) { return in.count(d.index()) != 0; })) {
          return std::nullopt;
        }
        std::size_t added = 0;
        for (const AtomId a : happening.effects.adds) {
          if (in.count(a.index()) == 0) continue;
          ++added;
          if (facts_.deletes(h, a)) return std::nullopt;
        }
        if (added > 1) return std::nullopt;
      }
    }
    // Whoever deletes the place needs it, so a dropped member never turns into nothing.
    for (const HappeningId h : task_.atom_deleters[place]) {
      if (!facts_.requires_true(h, place)) return std::nullopt;
    }
    // The dropped actions move the group only between the place and dropped members.
    for (const AtomId g : group) {
      if (g == place || atom_dropped_[g]) continue;
      for (const auto& touchers : {task_.atom_adders[g], task_.atom_deleters[g]}) {
        for (const HappeningId h : touchers) {
          if (action_dropped_[task_.happening(h).action]) return std::nullopt;
        }
      }
    }
    for (const HappeningId h : task_.atom_adders[place]) {
      if (!action_dropped_[task_.happening(h).action]) continue;
      const std::vector<AtomId> needed_deleted = needed_and_deleted(h);
      if (std::none_of(needed_deleted.begin(), needed_deleted.end(),
                       [&](AtomId d) { return in.count(d.index()) != 0 && atom_dropped_[d]; })) {
        return std::nullopt;
      }
    }
    verdict->group = groups_.size();
    for (const AtomId g : group) {
      if (g != place && atom_dropped_[g]) verdict->stand_in_atoms.push_back(g);
    }
    groups_.push_back({std::move(group), {}});
    return place_initially;
  }

  std::vector<AtomId> needed_and_deleted(HappeningId h) const {
    const Happening& happening = task_.happening(h);
    std::vector<AtomId> out;
    for (const AtomId d : happening.effects.deletes) {
      if (!facts_.requires_true(h, d)) continue;
      // A token the action gives back at its end is held, not a member.
      if (happening.kind == Kind::kStart && facts_.adds(task_.action(happening.action).end, d)) continue;
      out.push_back(d);
    }
    return out;
  }

  const TaskFacts& facts_;
  const ground::GroundTask& task_;
  const IdVector<AtomId, bool>& atom_dropped_;
  const IdVector<ActionId, bool>& action_dropped_;
  std::unordered_map<std::size_t, Verdict> verdicts_;
  std::vector<ExclusiveGroup> groups_;
  std::vector<std::pair<AtomId, AtomId>> always_equal_;
};

}  // namespace

ObjectProjector::ObjectProjector(const ground::GroundTask& task) : task_(task), facts_(std::make_unique<TaskFacts>(task)) {}

ObjectProjector::~ObjectProjector() = default;

std::variant<ProjectedTask, std::string> ObjectProjector::project(const std::vector<pddl::ObjectId>& kept,
                                                                  const std::vector<pddl::ObjectId>& dropped,
                                                                  AtomScope scope) const {
  const ground::GroundTask& task = task_;
  const TaskFacts& facts = *facts_;
  if (!task.timed_literals.empty()) return std::string("the task has timed initial literals");
  std::vector<bool> is_dropped(task.problem->objects.size(), false);
  std::vector<bool> is_kept(task.problem->objects.size(), false);
  for (const pddl::ObjectId o : dropped) is_dropped[o.index()] = true;
  for (const pddl::ObjectId o : kept) is_kept[o.index()] = true;
  auto names_any = [](const std::vector<pddl::ObjectId>& args, const std::vector<bool>& objects) {
    return std::any_of(args.begin(), args.end(), [&](pddl::ObjectId o) { return objects[o.index()]; });
  };
  IdVector<AtomId, bool> atom_dropped(task.atoms.size(), false);
  for (const AtomId a : task.atoms.ids()) atom_dropped[a] = names_any(task.atom(a).args, is_dropped);

  // An action is dropped if it names a dropped object or touches one's atoms.
  IdVector<ActionId, bool> action_dropped(task.actions.size(), false);
  auto touches_dropped = [&](const ground::Conjunction& c) {
    return std::any_of(c.literals.begin(), c.literals.end(), [&](const ground::Literal& l) { return atom_dropped[l.atom]; });
  };
  for (const ActionId id : task.actions.ids()) {
    const ground::GroundAction& action = task.action(id);
    bool drop = names_any(action.args, is_dropped) || touches_dropped(action.invariant);
    for (const HappeningId h : {action.start, action.end}) {
      const Happening& happening = task.happening(h);
      drop = drop || touches_dropped(happening.condition);
      for (const std::vector<AtomId>& effects : {all_adds(happening), all_deletes(happening)}) {
        drop = drop || std::any_of(effects.begin(), effects.end(), [&](AtomId a) { return atom_dropped[a]; });
      }
    }
    action_dropped[id] = drop;
  }

  // What the dropped actions write of the rest must be accounted for.
  ReleaseCheck releases(facts, atom_dropped, action_dropped);
  std::set<std::size_t> true_initially;
  for (const ActionId id : task.actions.ids()) {
    if (!action_dropped[id]) continue;
    const ground::GroundAction& action = task.action(id);
    for (const HappeningId h : {action.start, action.end}) {
      const Happening& happening = task.happening(h);
      for (const AtomId a : all_deletes(happening)) {
        if (!atom_dropped[a] && !facts.positive_only(a)) {
          return ground::action_name(task, action) + " deletes " + ground::atom_name(task, task.atom(a)) +
                 ", which is read negatively";
        }
      }
      for (const AtomId a : all_adds(happening)) {
        if (atom_dropped[a]) continue;
        const ReleaseCheck::Verdict& v = releases.check(a);
        if (!v.accounted()) {
          return ground::action_name(task, action) + " adds " + ground::atom_name(task, task.atom(a)) +
                 " in a way no invariant accounts for";
        }
        if (v.true_initially) true_initially.insert(a.index());
      }
      if (action.start == action.end) break;
    }
  }

  // The atoms kept, by scope.
  IdVector<AtomId, bool> keep(task.atoms.size(), false);
  for (const AtomId a : task.atoms.ids()) keep[a] = !atom_dropped[a];
  if (scope == AtomScope::kWrittenByKept) {
    IdVector<AtomId, bool> written(task.atoms.size(), false);
    for (const ActionId id : task.actions.ids()) {
      const ground::GroundAction& action = task.action(id);
      if (action_dropped[id] || !names_any(action.args, is_kept)) continue;
      for (const HappeningId h : {action.start, action.end}) {
        for (const AtomId a : all_adds(task.happening(h))) written[a] = true;
        for (const AtomId a : all_deletes(task.happening(h))) written[a] = true;
      }
    }
    for (const AtomId a : task.atoms.ids()) keep[a] = keep[a] && written[a];
  }

  ProjectedTask out;
  IdVector<AtomId, std::uint32_t> local(task.atoms.size(), UINT32_MAX);
  for (const AtomId a : task.atoms.ids()) {
    if (!keep[a]) continue;
    local[a] = static_cast<std::uint32_t>(out.atoms.size());
    out.atoms.push_back(a);
  }
  auto localize = [&](const ground::Conjunction& c) {
    LocalConjunction l;
    for (const ground::Literal& literal : c.literals) {
      if (local[literal.atom] == UINT32_MAX) continue;
      (literal.positive ? l.need_true : l.need_false).push_back(local[literal.atom]);
    }
    return l;
  };
  auto localize_atoms = [&](const std::vector<AtomId>& atoms) {
    std::vector<std::uint32_t> l;
    for (const AtomId a : atoms) {
      if (local[a] != UINT32_MAX) l.push_back(local[a]);
    }
    return l;
  };
  for (const AtomId a : task.initial_atoms) {
    if (local[a] != UINT32_MAX) true_initially.insert(a.index());
  }
  for (const std::size_t a : true_initially) {
    if (local[AtomId(a)] != UINT32_MAX) out.initial.push_back(local[AtomId(a)]);
  }
  std::sort(out.initial.begin(), out.initial.end());

  for (const ActionId id : task.actions.ids()) {
    if (action_dropped[id]) continue;
    const ground::GroundAction& action = task.action(id);
    // Conditional effects would need the state at the start kept until the end.
    for (const HappeningId h : {action.start, action.end}) {
      const Happening& happening = task.happening(h);
      for (const ground::ConditionalEffect& e : happening.conditional) {
        auto touched = [&](const std::vector<AtomId>& atoms) {
          return std::any_of(atoms.begin(), atoms.end(), [&](AtomId a) { return local[a] != UINT32_MAX; });
        };
        if (touched(e.effects.adds) || touched(e.effects.deletes)) {
          return ground::action_name(task, action) + " has conditional effects";
        }
      }
    }
    // An action that changes nothing kept only adds conditions and running states: leaving it
    // out of every sequence keeps each one valid.
    auto kept_atom = [&](AtomId a) { return local[a] != UINT32_MAX; };
    bool changes_kept = false;
    for (const HappeningId h : {action.start, action.end}) {
      const ground::EffectList& e = task.happening(h).effects;
      changes_kept = changes_kept || std::any_of(e.adds.begin(), e.adds.end(), kept_atom) ||
                     std::any_of(e.deletes.begin(), e.deletes.end(), kept_atom);
    }
    if (!changes_kept) continue;
    std::uint32_t durative = kNotRunning;
    if (action.durative) {
      durative = static_cast<std::uint32_t>(out.durative.size());
      out.durative.push_back(id);
      out.invariants.push_back(localize(action.invariant));
      out.end_of.push_back(0);
    }
    for (const HappeningId h : {action.start, action.end}) {
      const Happening& happening = task.happening(h);
      SnapRule rule{happening.kind, durative, localize(happening.condition), localize_atoms(happening.effects.adds),
                    localize_atoms(happening.effects.deletes), id};
      if (happening.kind == Kind::kEnd) out.end_of[durative] = static_cast<std::uint32_t>(out.snaps.size());
      out.snaps.push_back(std::move(rule));
      if (!action.durative) break;
    }
  }
  for (const ground::Conjunction& g : task.goal) out.goal.push_back(localize(g));

  // What the certificate needs: the groups and stand-ins of the kept atoms dropped actions add.
  std::unordered_map<std::size_t, std::size_t> group_index;
  auto group_of = [&](std::size_t g) {
    const auto [it, fresh] = group_index.emplace(g, out.groups.size());
    if (fresh) out.groups.push_back(releases.groups()[g]);
    return it->second;
  };
  for (const AtomId a : out.atoms) {
    if (!releases.checked(a)) continue;
    const ReleaseCheck::Verdict& v = releases.check(a);
    if (v.why == ReleaseCheck::Verdict::Why::kNeverDeleted) {
      out.never_deleted.push_back(local[a]);
    } else if (v.why == ReleaseCheck::Verdict::Why::kToken || v.why == ReleaseCheck::Verdict::Why::kPlace) {
      out.stand_ins.push_back({local[a], group_of(v.group), v.stand_in_atoms, v.stand_in_running});
    }
  }
  for (const auto& [a, b] : releases.always_equal()) {
    const auto known = [&](AtomId x, AtomId y) {
      return std::find(out.always_equal.begin(), out.always_equal.end(), std::pair{x, y}) != out.always_equal.end();
    };
    if (!known(a, b) && !known(b, a)) {
      out.always_equal.emplace_back(a, b);
    }
  }
  return out;
}

}  // namespace dartplan::solve::proofs
