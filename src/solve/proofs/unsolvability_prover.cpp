#include "unsolvability_prover.hpp"

#include <algorithm>
#include <chrono>
#include <new>
#include <thread>

#include "dartplan/core/thread_priority.hpp"

#include "../search/goal_groups.hpp"
#include "certificate_writer.hpp"
#include "repair_search.hpp"
#include "snap_reachability.hpp"

namespace dartplan::solve::proofs {

namespace {

std::string object_name(const ground::GroundTask& task, pddl::ObjectId o) { return task.problem->objects[o.index()].name; }

// "a", "a and b", "a, b and c".
std::string listed(const std::vector<std::string>& items) {
  std::string text;
  for (std::size_t i = 0; i < items.size(); ++i) text += (i == 0 ? "" : i + 1 == items.size() ? " and " : ", ") + items[i];
  return text;
}

std::string names(const ground::GroundTask& task, const std::vector<pddl::ObjectId>& objects) {
  std::vector<std::string> items;
  for (const pddl::ObjectId o : objects) items.push_back(object_name(task, o));
  return listed(items);
}

std::string explain(const ground::GroundTask& task, const ProjectionProof& proof) {
  const bool one = proof.kept.size() == 1;
  std::string goals;
  for (const ground::Literal& l : proof.goals) {
    goals += std::string(goals.empty() ? "" : " ") + (l.positive ? "" : "(not ") + ground::atom_name(task, task.atom(l.atom)) +
             (l.positive ? "" : ")");
  }
  if (proof.kept.empty()) {
    return "no sequence of happenings reaches the goal " + goals + " (" + std::to_string(proof.states) + " states of " +
           std::to_string(proof.atoms) + " atoms and " + std::to_string(proof.actions) + " actions, all explored)";
  }
  std::string text = names(task, proof.kept) + (one ? " cannot reach " : proof.kept.size() == 2 ? " cannot both reach " : " cannot all reach ") + goals +
                     ": no sequence of happenings of " + names(task, proof.kept) +
                     (proof.scope == AtomScope::kWrittenByKept ? " and of what their own actions change" : " and the rest of the task") +
                     " leads there";
  if (!proof.dropped.empty()) text += ", even with " + names(task, proof.dropped) + " set aside";
  text += " (" + std::to_string(proof.states) + " states of " + std::to_string(proof.atoms) + " atoms and " +
          std::to_string(proof.actions) + " actions, all explored)";
  if (proof.missing && !proof.missing->facts.empty()) {
    std::vector<std::string> facts;
    for (const NamedFact& f : proof.missing->facts) facts.push_back(f.text());
    text += "; they could with " + listed(facts) + " true at the start" + (proof.missing->minimal ? "" : " (not shown to be fewest)");
  }
  return text;
}

// The k-subsets of 0..n-1 in lexicographic order, to `visit` until it returns false.
template <class Visit>
bool for_each_subset(std::size_t n, std::size_t k, Visit visit) {
  std::vector<std::size_t> pick(k);
  for (std::size_t i = 0; i < k; ++i) pick[i] = i;
  while (true) {
    if (!visit(pick)) return false;
    std::size_t i = k;
    while (i > 0 && pick[i - 1] == n - k + i - 1) --i;
    if (i == 0) return true;
    ++pick[i - 1];
    for (std::size_t j = i; j < k; ++j) pick[j] = pick[j - 1] + 1;
  }
}

}  // namespace

std::optional<ProjectionProof> prove_by_projections(const ground::GroundTask& task, const ProverLimits& limits) {
  if (task.goal.size() != 1) return std::nullopt;  // a disjunctive goal: each disjunct would need its own proof
  std::vector<search::ObjectGroup> groups;
  for (search::ObjectGroup& g : search::goal_groups(task, task.goal.front())) {
    if (g.object) groups.push_back(std::move(g));
  }
  std::optional<ProjectionProof> found;
  auto stopped = [&] {
    return (limits.stop != nullptr && limits.stop->load()) || std::chrono::steady_clock::now() >= limits.until;
  };
  const ObjectProjector projector(task);
  // The small scope over every subset first: it is what proves most, at a fraction of the cost.
  // All atoms (every turnout's setting too) multiply the states: singles and pairs only, and a
  // tenth of the states. Without goal objects, the one projection is the whole task.
  for (const AtomScope scope : {AtomScope::kWrittenByKept, AtomScope::kAll}) {
    const bool all_atoms = scope == AtomScope::kAll;
    if (groups.empty() && !all_atoms) continue;
    const std::uint64_t max_states = all_atoms && !groups.empty() ? limits.max_states / 10 : limits.max_states;
    const std::size_t largest = groups.empty() ? 0 : std::min(all_atoms ? std::size_t{2} : limits.max_objects, groups.size());
    for (std::size_t k = groups.empty() ? 0 : 1; k <= largest && !found && !stopped(); ++k) {
      for_each_subset(groups.size(), k, [&](const std::vector<std::size_t>& pick) {
        if (stopped()) return false;
        std::vector<pddl::ObjectId> kept;
        std::vector<pddl::ObjectId> dropped;
        std::vector<ground::Literal> goals = groups.empty() ? task.goal.front().literals : std::vector<ground::Literal>{};
        for (std::size_t g = 0; g < groups.size(); ++g) {
          const bool keep = std::find(pick.begin(), pick.end(), g) != pick.end();
          (keep ? kept : dropped).push_back(*groups[g].object);
          if (keep) goals.insert(goals.end(), groups[g].goals.begin(), groups[g].goals.end());
        }
        auto projected = projector.project(kept, dropped, scope);
        if (std::holds_alternative<std::string>(projected)) return true;
        const ProjectedTask& projection = std::get<ProjectedTask>(projected);
        const Reachability r = explore_snap_sequences(projection, {max_states, limits.certificate, false, limits.stop, limits.until});
        if (r.verdict != Reachability::Verdict::kGoalUnreachable) return true;
        const std::size_t instants = static_cast<std::size_t>(std::count_if(
            projection.snaps.begin(), projection.snaps.end(),
            [](const SnapRule& s) { return s.kind == ground::Happening::Kind::kInstant; }));
        ProjectionProof proof{kept, dropped, goals, scope, projection.atoms.size(), projection.durative.size() + instants,
                              r.states, {}, {}, std::nullopt};
        if (limits.missing_facts) {
          try {
            proof.missing = find_missing_facts(task, proof, limits);
          } catch (const std::exception&) {
            proof.missing.reset();  // an explanation that fails leaves the proof as it is
          }
        }
        proof.explanation = explain(task, proof);
        if (limits.certificate) proof.certificate = write_certificate(task, projection, r.reached, proof.explanation);
        found = std::move(proof);
        return false;
      });
    }
    if (found) break;
  }
  return found;
}

BackgroundProver::BackgroundProver(const ground::GroundTask& task, double seconds, ProverLimits limits,
                                   std::function<void()> on_proof)
    : thread_([this, &task, seconds, limits, on_proof = std::move(on_proof)]() mutable {
        struct MarkDone {
          std::atomic<bool>& done;
          ~MarkDone() { done = true; }
        } mark{done_};
        // The proof of no plan is for the rare task that has none; where there is a plan the
        // searches find it, and on two cores their threads need both (the paper suite's
        // disrupted VL1 p179: the solo plans took 13 s with this thread and the sequential
        // search beside them).
        lower_this_thread_priority();
        limits.stop = &stop_;
        limits.until = std::chrono::steady_clock::now() +
                       std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(seconds));
        std::optional<ProjectionProof> proof;
        try {
          proof = prove_by_projections(task, limits);
        } catch (const std::bad_alloc&) {
          return;  // out of memory: no proof, the planner goes on
        }
        if (!proof) return;
        {
          const std::lock_guard<std::mutex> lock(mutex_);
          proof_ = std::move(proof);
        }
        on_proof();
      }) {}

BackgroundProver::~BackgroundProver() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

void BackgroundProver::wait(const std::atomic<bool>& interrupted) {
  while (!done_ && !interrupted) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

std::optional<ProjectionProof> BackgroundProver::proof() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return proof_;
}

}  // namespace dartplan::solve::proofs
