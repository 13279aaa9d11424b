#pragma once

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "dartplan/ground/ground_task.hpp"

namespace dartplan::solve {

inline constexpr std::int64_t kNever = INT64_MAX;

// The task for the bounds below, which read positive conditions only: each atom read negatively
// gets a complement atom (after the task's own), true initially where the atom is not, added by
// the effects that delete the atom and deleted by those that add it; negative conditions read
// the complement instead. Happenings and actions keep their ids. nullopt when nothing is read
// negatively (use the task itself).
std::optional<ground::GroundTask> complement_negations(const ground::GroundTask& task);

// The earliest time (units) each atom can be added and each happening can happen, by the
// relaxation below; kNever if not at all.
struct EarliestTimes {
  IdVector<ground::AtomId, std::int64_t> atoms;
  IdVector<ground::HappeningId, std::int64_t> happenings;
};
EarliestTimes earliest_times(const ground::GroundTask& task, std::int64_t epsilon_units);

// An admissible lower bound on the makespan, in units: the earliest time each atom can be added
// when deletes and resource conflicts are ignored (temporal h-max). A happening reads an atom an
// ε after the happening that added it; an end comes its minimal duration after its start;
// conditional effects count as unconditional; a timed literal's atom is there from its time. The
// goal's bound is the latest of its atoms (the best disjunct), where an atom a timed literal adds
// counts 0: the goal is read after the last literal, and the makespan ends with the last action
// (a plan may end long before the literal that completes its goal). nullopt if the goal is
// unreachable.
std::optional<std::int64_t> makespan_lower_bound(const ground::GroundTask& task, std::int64_t epsilon_units);
std::optional<std::int64_t> makespan_lower_bound(const ground::GroundTask& task, const EarliestTimes& times);

// Temporal h²: as above, but over pairs of atoms, so that two atoms one happening cannot leave
// together (it deletes one, or the other only ever comes with a third it deletes) are seen to
// need more. Deletes count; conditional effects add unconditionally and never delete; numeric
// conditions and negative literals are ignored. nullopt where the task has timed literals or
// the work would exceed `budget` (about atoms² × happenings × conditions inner steps).
struct PairBound {
  std::optional<std::int64_t> makespan;  // nullopt: no state holds the goal
  IdVector<ground::HappeningId, std::int64_t> happenings;  // earliest time of each happening; kNever if never
  // Two goal atoms no state can hold together (of the first disjunct), when makespan is nullopt.
  std::optional<std::pair<ground::AtomId, ground::AtomId>> never_together;
};
std::optional<PairBound> pair_lower_bound(const ground::GroundTask& task, std::int64_t epsilon_units,
                                          std::uint64_t budget = 50'000'000);

// A one-machine bound over unary resources: atoms that only the actions holding them write,
// each taking them all at its start (needing one) and giving them all back at its end, so that
// those actions run one at a time, an ε apart (a single-track segment both directions use).
// Where an object's goal is a position (an atom of a predicate with the object first, of which
// at most one holds: every action adding one needs and deletes another at its start), and every
// way there in the graph of its moves uses a holder, the object has a job on the resource:
// released at the earliest a holder can start (`earliest`: the h-max or h² times), lasting the
// shortest holder, with the tail of the shortest way on from where a holder leads. The bound is
// Jackson's: for the jobs released no earlier than one job and with tails no shorter than
// another's, that release, their durations and ε gaps, and that tail; the best over resources.
// nullopt where there is no resource with two such jobs, or the work would exceed `budget`.
struct ResourceBound {
  std::int64_t makespan = 0;
  std::vector<ground::AtomId> resource;  // the atoms of the resource that gives it
  std::size_t jobs = 0;
};
std::optional<ResourceBound> resource_lower_bound(const ground::GroundTask& task,
                                                  const IdVector<ground::HappeningId, std::int64_t>& earliest,
                                                  std::int64_t epsilon_units, std::uint64_t budget = 50'000'000);

// The one-machine bounds of all those resources at once, a job shop: each object's job on every
// resource every way to its goal holds, ordered where every way holds one before it first holds
// the other (a train's single-track segments, in the order of its line), the later starting at
// least the shortest way between them after the earlier; on each resource one job at a time, an
// ε apart; releases and tails as above. The least makespan of a schedule is a bound: found by
// SMT, bisected between `at_least` (a bound known) and `at_most` (a plan's makespan, which no
// relaxation's optimum exceeds) while `seconds` last; each makespan without a schedule makes the
// next one a bound. nullopt where it proves nothing above `at_least`, or the resources' pairs of
// jobs number more than `most_pairs`.
struct JobShopBound {
  std::int64_t makespan = 0;
  std::size_t jobs = 0;
  std::size_t resources = 0;
  std::size_t precedences = 0;
  bool exact = false;  // the relaxation's optimum (else the clock stopped the bisection)
};
std::optional<JobShopBound> job_shop_lower_bound(const ground::GroundTask& task,
                                                 const IdVector<ground::HappeningId, std::int64_t>& earliest,
                                                 std::int64_t epsilon_units, std::int64_t at_least, std::int64_t at_most,
                                                 double seconds, std::size_t most_pairs = 20'000);

// By happening, a lower bound on the time from it to the end of any plan that holds it (units;
// 0 where none is known): where the happening puts an object at a position (as
// resource_lower_bound reads them) from which its goal position is a way of moves away, the
// least time of that way. The object's later moves are its own, so this holds as well for the
// end of a part of a plan that holds the object's moves (a neighbourhood's).
IdVector<ground::HappeningId, std::int64_t> times_to_end(const ground::GroundTask& task, std::int64_t epsilon_units);

}  // namespace dartplan::solve
