#include "repair_search.hpp"

#include <algorithm>
#include <set>

#include "dartplan/ground/grounder.hpp"
#include "dartplan/ground/normalizer.hpp"
#include "dartplan/ground/simplifier.hpp"
#include "snap_projection.hpp"
#include "snap_reachability.hpp"

namespace dartplan::solve::proofs {

namespace {

using FactKey = std::vector<std::uint32_t>;  // the predicate, then the objects

// Candidates beyond these are not tried: the grounding would grow too large, or the actions they
// enable would need too much made up.
constexpr std::size_t kMaxCandidates = 200'000;
constexpr std::size_t kMaxMissingPerAction = 4;

FactKey key_of(const pddl::Atom& atom) {
  FactKey key{static_cast<std::uint32_t>(atom.predicate.index())};
  for (const pddl::Term& t : atom.args) key.push_back(t.id);
  return key;
}

pddl::Atom atom_of(const FactKey& key) {
  pddl::Atom atom;
  atom.predicate = pddl::PredicateId{key[0]};
  for (std::size_t i = 1; i < key.size(); ++i) atom.args.push_back(pddl::Term::object(pddl::ObjectId{key[i]}));
  return atom;
}

// The schemas' normal forms and which predicates may be made up.
struct Schemas {
  std::vector<std::vector<ground::NormalAction>> variants;  // by schema
  std::vector<bool> may_add;  // by predicate: some condition needs it true, no goal names it

  Schemas(const pddl::Domain& domain, const pddl::Problem& problem) : may_add(domain.predicates.size(), false) {
    const ground::Normalizer normalizer(domain, problem);
    for (std::uint32_t s = 0; s < domain.actions.size(); ++s) {
      variants.push_back(normalizer.normalize_action(s));
      for (const ground::NormalAction& v : variants.back()) {
        for (const ground::NormalLiteral& l : v.condition) {
          if (l.kind == ground::NormalLiteral::Kind::kAtom && l.positive) may_add[l.atom.predicate.index()] = true;
        }
      }
    }
    for (const ground::NormalConjunction& goal : normalizer.normalize_goal()) {
      for (const ground::NormalLiteral& l : goal) {
        if (l.kind == ground::NormalLiteral::Kind::kAtom) may_add[l.atom.predicate.index()] = false;
      }
    }
  }

  // The atoms a ground action needs true, at any of its times, with its arguments in place.
  std::vector<FactKey> needs(const ground::GroundAction& action) const {
    std::vector<FactKey> out;
    for (const ground::NormalAction& v : variants[action.schema]) {
      if (v.variant != action.variant) continue;
      for (const ground::NormalLiteral& l : v.condition) {
        if (l.kind != ground::NormalLiteral::Kind::kAtom || !l.positive) continue;
        FactKey key{static_cast<std::uint32_t>(l.atom.predicate.index())};
        for (const pddl::Term& t : l.atom.args) key.push_back(t.is_variable() ? packed(action.args[t.id]) : t.id);
        out.push_back(std::move(key));
      }
    }
    return out;
  }
};

// Facts of `predicate` that differ from one that holds in the last argument only, which takes
// any object of its type: (track-gauge p5 p2 broad) beside (track-gauge p5 p2 meter), (train-
// not-blocked t1 p5) beside (train-not-blocked t1 p3). The last argument only, as in an
// attribute's value: varying the others would make up tracks between points that are not
// neighbours.
std::set<FactKey> last_argument_off(const std::set<FactKey>& holding, std::uint32_t predicate, const std::vector<pddl::ObjectId>& values) {
  std::set<FactKey> out;
  for (auto it = holding.lower_bound(FactKey{predicate}); it != holding.end() && (*it)[0] == predicate; ++it) {
    if (it->size() < 2) continue;
    for (const pddl::ObjectId value : values) {
      FactKey other = *it;
      other.back() = packed(value);
      if (holding.count(other) == 0) out.insert(std::move(other));
      if (out.size() > kMaxCandidates) return {};
    }
  }
  return out;
}

bool names_any(const ground::GroundAction& action, const std::vector<pddl::ObjectId>& objects) {
  return std::any_of(action.args.begin(), action.args.end(),
                     [&](pddl::ObjectId o) { return std::find(objects.begin(), objects.end(), o) != objects.end(); });
}

NamedFact named(const pddl::Domain& domain, const pddl::Problem& problem, const FactKey& key) {
  NamedFact fact{domain.predicates[key[0]].name, {}};
  for (std::size_t i = 1; i < key.size(); ++i) fact.args.push_back(problem.objects[key[i]].name);
  return fact;
}

// The proof's projection of the task with `added` true at the start.
class RepairedProjection {
 public:
  RepairedProjection(const pddl::Domain& domain, const pddl::Problem& problem, const Schemas& schemas, const ProjectionProof& proof,
                     const ProverLimits& limits)
      : domain_(domain), problem_(problem), schemas_(schemas), proof_(proof), limits_(limits) {}

  enum class Answer { kReaches, kNoWay, kUnknown };

  // With `used`: where it reaches the goal, the facts of `added` the actions on its way need.
  Answer reaches(const std::vector<FactKey>& added, bool explore = true, std::vector<FactKey>* used = nullptr) const {
    pddl::Problem widened = problem_;
    for (const FactKey& f : added) widened.init_facts.push_back(atom_of(f));
    const ground::GroundTask task = ground::simplify(ground::ground(domain_, widened));
    if (!task.solvable_in_relaxation()) return Answer::kNoWay;
    const ObjectProjector projector(task);
    auto projected = projector.project(proof_.kept, proof_.dropped, proof_.scope);
    if (std::holds_alternative<std::string>(projected)) return Answer::kUnknown;
    if (!explore) return Answer::kReaches;
    const ProjectedTask& projection = std::get<ProjectedTask>(projected);
    const Reachability r = explore_snap_sequences(projection, {limits_.max_states, false, used != nullptr, limits_.stop, limits_.until});
    if (r.verdict == Reachability::Verdict::kGaveUp) return Answer::kUnknown;
    if (r.verdict != Reachability::Verdict::kGoalReachable) return Answer::kNoWay;
    if (used != nullptr) {
      const std::set<FactKey> offered(added.begin(), added.end());
      std::set<FactKey> needed;
      for (const std::uint32_t snap : r.path) {
        for (const FactKey& f : schemas_.needs(task.action(projection.snaps[snap].action))) {
          if (offered.count(f) != 0) needed.insert(f);
        }
      }
      used->assign(needed.begin(), needed.end());
    }
    return Answer::kReaches;
  }

 private:
  const pddl::Domain& domain_;
  const pddl::Problem& problem_;
  const Schemas& schemas_;
  const ProjectionProof& proof_;
  const ProverLimits& limits_;
};

}  // namespace

std::optional<MissingFacts> find_missing_facts(const ground::GroundTask& task, const ProjectionProof& proof, const ProverLimits& limits) {
  const pddl::Domain& domain = *task.domain;
  const pddl::Problem& problem = *task.problem;
  auto stopped = [&] { return (limits.stop != nullptr && limits.stop->load()) || std::chrono::steady_clock::now() >= limits.until; };
  const Schemas schemas(domain, problem);
  std::set<FactKey> holding;
  for (const pddl::Atom& fact : problem.init_facts) holding.insert(key_of(fact));
  std::set<FactKey> near;
  const ground::Normalizer types(domain, problem);
  for (std::uint32_t p = 0; p < domain.predicates.size(); ++p) {
    if (!schemas.may_add[p] || domain.predicates[p].params.size() < 2) continue;
    const std::set<FactKey> off = last_argument_off(holding, p, types.objects_of(domain.predicates[p].params.back().types));
    near.insert(off.begin(), off.end());
    if (near.size() > kMaxCandidates) return std::nullopt;
  }
  if (near.empty() || stopped()) return std::nullopt;

  // Candidates: what the kept objects' actions need of those facts, with all of them true.
  std::set<FactKey> candidates;
  {
    pddl::Problem widened = problem;
    for (const FactKey& f : near) widened.init_facts.push_back(atom_of(f));
    const ground::GroundTask grounded = ground::ground(domain, widened);
    for (const ground::GroundAction& action : grounded.actions) {
      if (!names_any(action, proof.kept)) continue;
      std::vector<FactKey> missing;
      for (FactKey& f : schemas.needs(action)) {
        if (near.count(f) != 0) missing.push_back(std::move(f));
      }
      if (missing.size() <= kMaxMissingPerAction) candidates.insert(missing.begin(), missing.end());
    }
  }
  // A predicate whose candidates make the projection inapplicable (a point free where a train
  // stands breaks the group of the point) is no cause: left out.
  const RepairedProjection repaired(domain, problem, schemas, proof, limits);
  std::vector<FactKey> all;
  for (auto it = candidates.begin(); it != candidates.end() && !stopped();) {
    const std::uint32_t predicate = (*it)[0];
    std::vector<FactKey> of_predicate;
    for (; it != candidates.end() && (*it)[0] == predicate; ++it) of_predicate.push_back(*it);
    if (repaired.reaches(of_predicate, false) != RepairedProjection::Answer::kUnknown) {
      all.insert(all.end(), of_predicate.begin(), of_predicate.end());
    }
  }
  if (all.empty() || stopped()) return std::nullopt;
  // Only what the way found uses: it stays a way with the rest left out.
  std::vector<FactKey> used;
  if (repaired.reaches(all, true, &used) != RepairedProjection::Answer::kReaches) return std::nullopt;
  all = std::move(used);

  // Deletion-based: each left out in turn, kept only where the goal is lost without it. Facts
  // about the kept objects themselves (t1 of another gauge) go first, so that what remains is
  // about the world around them where it can be.
  std::stable_partition(all.begin(), all.end(), [&](const FactKey& f) {
    return std::any_of(f.begin() + 1, f.end(), [&](std::uint32_t o) {
      return std::find(proof.kept.begin(), proof.kept.end(), pddl::ObjectId{o}) != proof.kept.end();
    });
  });
  MissingFacts out;
  std::vector<bool> needed(all.size(), true);
  for (std::size_t c = 0; c < all.size(); ++c) {
    if (stopped()) {
      out.minimal = false;
      break;
    }
    needed[c] = false;
    std::vector<FactKey> rest;
    for (std::size_t i = 0; i < all.size(); ++i) {
      if (needed[i]) rest.push_back(all[i]);
    }
    const RepairedProjection::Answer answer = repaired.reaches(rest);
    if (answer != RepairedProjection::Answer::kReaches) needed[c] = true;
    if (answer == RepairedProjection::Answer::kUnknown) out.minimal = false;
  }
  for (std::size_t c = 0; c < all.size(); ++c) {
    if (needed[c]) out.facts.push_back(named(domain, problem, all[c]));
  }
  return out;
}

}  // namespace dartplan::solve::proofs
