#pragma once

// Re-checks an unsolvability certificate against a task, as `validate` checks a plan: with its
// own rules, none of the prover's code. It grounds the task with the project's grounder (whose
// relaxed reachability drops only actions no plan can use) and then needs nothing but the
// snap-action semantics of PDDL 2.1: every plan is also a sequence of snap actions (starts,
// ends, instantaneous actions, timed literals), each reading its conditions in the state
// before it, every running action's invariant holding after each one, the goal at the end with
// nothing running.
//
// A certificate (text, one item a line, `;` comments) claims an inductive invariant:
//
//   dartplan-unsolvability-certificate 1
//   atom (train-at t1 p1)             the atoms tracked, in order (bit i of a state)
//   action @(drive t1 p1 p2 s1)       the durative actions whose running is tracked (index j)
//   group (free p3) (train-at t3 p3) @(drive t3 p2 p3 s2)
//                                     at most one member holds in any state: atoms, and running
//                                     actions (`@`, `#v` for a condition's variant v) counted once
//                                     per instance; checked here
//   stand-in (free p3) 0 (train-at t3 p3)
//                                     the abstraction counts (free p3) true where a named member
//                                     of group 0 holds
//   equal (a) (b)                     two atoms always equal (checked: same writers, same start)
//   state 3f0 2 5*                    an abstract state: hex bits over the tracked atoms (the first
//                                     atom the lowest bit of the first digit), the tracked actions
//                                     running, `*` for more than once
//
// It proves the task unsolvable when (1) every group is exclusive, (2) the initial state's
// abstraction is a listed state, (3) every snap action of the task, applied to any full state
// whose abstraction is listed, leads to a state whose abstraction is listed or is below a listed
// one in atoms never read negatively (more of those only enables more), and (4) no listed state
// without tracked actions running may satisfy a goal disjunct. Untracked atoms and numbers are
// taken as possibly anything.

#include <cstddef>
#include <memory>
#include <string>

#include "dartplan/ground/ground_task.hpp"
#include "dartplan/pddl/source.hpp"

namespace dartplan::validate {

struct CertificateVerdict {
  bool proves = false;
  std::string reason;  // why not, with the certificate's line, or what was checked
  std::size_t atoms = 0;
  std::size_t actions = 0;
  std::size_t groups = 0;
  std::size_t states = 0;
};

// A malformed certificate throws pddl::SyntaxError at its line and column; one that names what
// this task does not have, or claims what does not hold, is a verdict that does not prove.
CertificateVerdict check_certificate(const ground::GroundTask& task, std::shared_ptr<const pddl::SourceFile> file);
CertificateVerdict check_certificate_file(const ground::GroundTask& task, const std::string& path);

}  // namespace dartplan::validate
