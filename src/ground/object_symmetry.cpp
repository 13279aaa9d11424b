#include "dartplan/ground/object_symmetry.hpp"

#include <algorithm>
#include <tuple>

namespace dartplan::ground {

namespace {

// What an automorphism keeps of an object: the same for every member of a class.
struct Signature {
  std::vector<pddl::TypeId> types;
  std::size_t actions = 0;
  std::size_t atoms = 0;
  std::size_t initial = 0;
  auto operator<=>(const Signature&) const = default;
};

bool symmetric_kind(const GroundTask& task) {
  if (!task.fluents.empty()) return false;  // values would have to be compared as well
  return std::none_of(task.happenings.begin(), task.happenings.end(),
                      [](const Happening& h) { return !h.conditional.empty(); });
}

template <class T>
void add_unique(std::vector<T>& list, T item) {
  if (list.empty() || list.back() != item) list.push_back(item);
}

}  // namespace

ObjectSymmetry::ObjectSymmetry(const GroundTask& task, std::size_t max_pair_checks) : task_(task) {
  if (!symmetric_kind(task) || task.problem == nullptr) return;
  const std::size_t objects = task.problem->objects.size();
  actions_of_.resize(objects);
  atoms_of_.resize(objects);
  initial_.assign(task.atoms.size(), false);
  for (const AtomId a : task.initial_atoms) initial_[a.index()] = true;
  for (const AtomId id : task.atoms.ids()) {
    const GroundAtom& atom = task.atom(id);
    atom_index_.emplace(std::make_pair(atom.predicate, atom.args), id);
    std::vector<pddl::ObjectId> named = atom.args;
    std::sort(named.begin(), named.end());
    named.erase(std::unique(named.begin(), named.end()), named.end());
    for (const pddl::ObjectId o : named) atoms_of_[o.index()].push_back(id);
  }
  for (const ActionId id : task.actions.ids()) {
    const GroundAction& action = task.action(id);
    action_index_.emplace(std::make_tuple(action.schema, action.variant, action.args), id);
    // Ids ascend, so each list is sorted; an action naming an object twice is listed once.
    for (const pddl::ObjectId o : action.args) add_unique(actions_of_[o.index()], id);
  }
  for (const Conjunction& disjunct : task.goal) {
    goal_.push_back(disjunct.literals);
    std::sort(goal_.back().begin(), goal_.back().end());
  }
  std::sort(goal_.begin(), goal_.end());
  for (const TimedInitialLiteral& til : task.timed_literals) timed_.emplace_back(til.time, til.literal);
  std::sort(timed_.begin(), timed_.end());
  // Classes grow in id order among objects of one signature: an object joins the first class
  // whose first member it can be swapped with.
  std::map<Signature, std::vector<std::size_t>> classes_by_signature;  // indexes into candidates
  std::vector<std::vector<pddl::ObjectId>> candidates;
  std::size_t checks = 0;
  for (std::size_t i = task.problem->num_constants; i < objects; ++i) {
    const pddl::ObjectId o{i};
    if (actions_of_[i].empty()) continue;  // no action names it: nothing to order
    Signature signature{task.problem->objects[i].types, actions_of_[i].size(), atoms_of_[i].size(), 0};
    for (const AtomId a : atoms_of_[i]) signature.initial += initial_[a.index()] ? 1 : 0;
    std::vector<std::size_t>& same = classes_by_signature[signature];
    bool joined = false;
    for (const std::size_t c : same) {
      if (checks >= max_pair_checks) break;
      ++checks;
      if (transposition_maps_task(candidates[c].front(), o)) {
        candidates[c].push_back(o);
        joined = true;
        break;
      }
    }
    if (!joined) {
      same.push_back(candidates.size());
      candidates.push_back({o});
    }
  }
  for (auto& c : candidates) {
    if (c.size() >= 2) classes_.push_back(std::move(c));
  }
}

std::optional<AtomId> ObjectSymmetry::image_atom(AtomId atom, pddl::ObjectId a, pddl::ObjectId b) const {
  const GroundAtom& g = task_.atom(atom);
  if (std::find(g.args.begin(), g.args.end(), a) == g.args.end() && std::find(g.args.begin(), g.args.end(), b) == g.args.end()) {
    return atom;
  }
  std::vector<pddl::ObjectId> args = g.args;
  for (pddl::ObjectId& o : args) o = o == a ? b : (o == b ? a : o);
  const auto it = atom_index_.find(std::make_pair(g.predicate, args));
  if (it == atom_index_.end()) return std::nullopt;
  return it->second;
}

std::optional<std::vector<Literal>> ObjectSymmetry::renamed(const std::vector<Literal>& literals, pddl::ObjectId a,
                                                            pddl::ObjectId b) const {
  std::vector<Literal> out;
  out.reserve(literals.size());
  for (const Literal& l : literals) {
    const std::optional<AtomId> image = image_atom(l.atom, a, b);
    if (!image) return std::nullopt;
    out.push_back({*image, l.positive});
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool ObjectSymmetry::same_renamed(const Conjunction& x, const Conjunction& y, pddl::ObjectId a, pddl::ObjectId b) const {
  if (!x.numeric.empty() || !y.numeric.empty()) return false;
  std::optional<std::vector<Literal>> mapped = renamed(x.literals, a, b);
  std::vector<Literal> target = y.literals;
  std::sort(target.begin(), target.end());
  if (!mapped || *mapped != target) return false;
  std::vector<AtomId> read;
  for (const AtomId atom : x.also_read) {
    const std::optional<AtomId> image = image_atom(atom, a, b);
    if (!image) return false;
    read.push_back(*image);
  }
  std::vector<AtomId> read_target = y.also_read;
  std::sort(read.begin(), read.end());
  std::sort(read_target.begin(), read_target.end());
  return read == read_target;
}

bool ObjectSymmetry::same_renamed(const EffectList& x, const EffectList& y, pddl::ObjectId a, pddl::ObjectId b) const {
  if (!x.numeric.empty() || !y.numeric.empty()) return false;
  auto same_atoms = [&](const std::vector<AtomId>& from, std::vector<AtomId> to) {
    std::vector<AtomId> mapped;
    for (const AtomId atom : from) {
      const std::optional<AtomId> image = image_atom(atom, a, b);
      if (!image) return false;
      mapped.push_back(*image);
    }
    std::sort(mapped.begin(), mapped.end());
    std::sort(to.begin(), to.end());
    return mapped == to;
  };
  return same_atoms(x.adds, y.adds) && same_atoms(x.deletes, y.deletes);
}

bool ObjectSymmetry::transposition_maps_task(pddl::ObjectId a, pddl::ObjectId b) const {
  for (const pddl::ObjectId o : {a, b}) {
    for (const AtomId atom : atoms_of_[o.index()]) {
      const std::optional<AtomId> image = image_atom(atom, a, b);
      if (!image || initial_[image->index()] != initial_[atom.index()]) return false;
    }
  }
  // The goal's disjuncts, and the timed literals, as sets.
  std::vector<std::vector<Literal>> goal_image;
  for (const Conjunction& disjunct : task_.goal) {
    if (!disjunct.numeric.empty()) return false;
    std::optional<std::vector<Literal>> image = renamed(disjunct.literals, a, b);
    if (!image) return false;
    goal_image.push_back(std::move(*image));
  }
  std::sort(goal_image.begin(), goal_image.end());
  if (goal_ != goal_image) return false;
  std::vector<std::pair<Rational, Literal>> timed_image;
  for (const TimedInitialLiteral& til : task_.timed_literals) {
    const std::optional<AtomId> image = image_atom(til.literal.atom, a, b);
    if (!image) return false;
    timed_image.emplace_back(til.time, Literal{*image, til.literal.positive});
  }
  std::sort(timed_image.begin(), timed_image.end());
  if (timed_ != timed_image) return false;
  std::vector<pddl::ObjectId> renaming(task_.problem->objects.size());
  for (std::size_t i = 0; i < renaming.size(); ++i) renaming[i] = pddl::ObjectId{i};
  std::swap(renaming[a.index()], renaming[b.index()]);
  for (const pddl::ObjectId o : {a, b}) {
    for (const ActionId x : actions_of_[o.index()]) {
      const std::optional<ActionId> y = image(x, renaming);
      if (!y) return false;
      const GroundAction& from = task_.action(x);
      const GroundAction& to = task_.action(*y);
      if (from.durative != to.durative || from.duration.lower != to.duration.lower ||
          from.duration.upper != to.duration.upper || from.duration.depends_on_state() || to.duration.depends_on_state()) {
        return false;
      }
      if (!same_renamed(from.invariant, to.invariant, a, b)) return false;
      for (const auto& [h, k] : {std::make_pair(from.start, to.start), std::make_pair(from.end, to.end)}) {
        if (!same_renamed(task_.happening(h).condition, task_.happening(k).condition, a, b) ||
            !same_renamed(task_.happening(h).effects, task_.happening(k).effects, a, b)) {
          return false;
        }
      }
    }
  }
  return true;
}

std::optional<ActionId> ObjectSymmetry::image(ActionId action, const std::vector<pddl::ObjectId>& renaming) const {
  const GroundAction& g = task_.action(action);
  std::vector<pddl::ObjectId> args = g.args;
  for (pddl::ObjectId& o : args) o = renaming[o.index()];
  const auto it = action_index_.find(std::make_tuple(g.schema, g.variant, args));
  if (it == action_index_.end()) return std::nullopt;
  return it->second;
}

std::vector<pddl::ObjectId> ObjectSymmetry::first_use_order(const std::vector<std::pair<ActionId, std::int64_t>>& plan) const {
  const std::size_t objects = task_.problem ? task_.problem->objects.size() : 0;
  std::vector<pddl::ObjectId> renaming(objects);
  for (std::size_t i = 0; i < objects; ++i) renaming[i] = pddl::ObjectId{i};
  std::vector<std::int64_t> first(objects, INT64_MAX);
  for (const auto& [action, start] : plan) {
    for (const pddl::ObjectId o : task_.action(action).args) first[o.index()] = std::min(first[o.index()], start);
  }
  for (const std::vector<pddl::ObjectId>& members : classes_) {
    std::vector<pddl::ObjectId> by_use = members;
    std::stable_sort(by_use.begin(), by_use.end(),
                     [&](pddl::ObjectId x, pddl::ObjectId y) { return first[x.index()] < first[y.index()]; });
    for (std::size_t i = 0; i < members.size(); ++i) renaming[by_use[i].index()] = members[i];
  }
  return renaming;
}

}  // namespace dartplan::ground
