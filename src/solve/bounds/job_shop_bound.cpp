#include <z3++.h>

#include <algorithm>
#include <chrono>

#include "dartplan/solve/lower_bound.hpp"
#include "resource_jobs.hpp"

namespace dartplan::solve {

namespace {

using ground::ActionId;

// The positions reachable from the initial one without the moves `banned` marks.
std::vector<bool> positions_reachable_without(const Positions& p, const IdVector<ActionId, bool>& banned) {
  std::vector<bool> seen(p.atoms.size(), false);
  if (p.initial == kNoPosition) return seen;
  std::vector<std::uint32_t> stack{p.initial};
  seen[p.initial] = true;
  while (!stack.empty()) {
    const std::uint32_t at = stack.back();
    stack.pop_back();
    for (const std::uint32_t i : p.leaving[at]) {
      const Move& m = p.moves[i];
      if (!banned[m.action] && !seen[m.to]) {
        seen[m.to] = true;
        stack.push_back(m.to);
      }
    }
  }
  return seen;
}

// One object's job on one machine, and the moves of the object that hold the machine's resource.
struct Operation {
  std::uint32_t machine;
  const ResourceJob* job;
  std::vector<std::uint32_t> moves;  // into the target's positions.moves
};

// One object's job `after` starts `lag` or more after its job `before` (job_shop_lower_bound).
struct Precedence {
  std::size_t before;  // operation indices
  std::size_t after;
  std::int64_t lag;  // from the start of `before` to the start of `after`
};

}  // namespace

std::optional<JobShopBound> job_shop_lower_bound(const ground::GroundTask& task,
                                                 const IdVector<ground::HappeningId, std::int64_t>& earliest,
                                                 std::int64_t epsilon_units, std::int64_t at_least, std::int64_t at_most,
                                                 double seconds, std::size_t most_pairs) {
  const auto started = std::chrono::steady_clock::now();
  // The table's work within the time too (on the paper suite's VL3, 50 M inner steps took 1.6 s);
  // the machines found before it runs out are a relaxation as well.
  constexpr double kWorkPerSecond = 20e6;
  const JobTable table = resource_jobs(task, earliest, epsilon_units, static_cast<std::uint64_t>(seconds * kWorkPerSecond));
  // The operations: every object's job on every machine, with the object's moves there.
  std::vector<Operation> operations;
  std::vector<std::vector<std::size_t>> of_target(table.targets.size());
  std::vector<std::vector<std::size_t>> of_machine(table.machines.size());
  std::size_t pairs = 0;
  for (std::uint32_t k = 0; k < table.machines.size(); ++k) {
    const Machine& machine = table.machines[k];
    pairs += machine.jobs.size() * (machine.jobs.size() - 1) / 2;
    for (const ResourceJob& job : machine.jobs) {
      Operation op{k, &job, {}};
      if (job.target) {
        const Positions& p = table.targets[*job.target].positions;
        std::vector<ActionId> holders = job.holders;
        std::sort(holders.begin(), holders.end());
        for (std::uint32_t i = 0; i < p.moves.size(); ++i) {
          if (std::binary_search(holders.begin(), holders.end(), p.moves[i].action)) op.moves.push_back(i);
        }
        of_target[*job.target].push_back(operations.size());
      }
      of_machine[k].push_back(operations.size());
      operations.push_back(std::move(op));
    }
  }
  if (pairs == 0 || pairs > most_pairs) return std::nullopt;

  // An object's job on r1 comes before its job on r2 where no position from which a move holds
  // r2 is reachable without holding r1 (and no move holds both): every plan holds r1 before it
  // first holds r2. Of the two holds, the later starts at least the shortest way from where the
  // first's move leads to where the second's starts (and an ε to read it) after the first.
  std::vector<Precedence> precedences;
  IdVector<ActionId, bool> banned(task.actions.size(), false);
  for (std::uint32_t t = 0; t < table.targets.size(); ++t) {
    const Positions& p = table.targets[t].positions;
    for (const std::size_t a : of_target[t]) {
      const Operation& first = operations[a];
      for (const ActionId h : first.job->holders) banned[h] = true;
      const std::vector<bool> reachable = positions_reachable_without(p, banned);
      const std::vector<std::int64_t> after = times_after(p, first.moves, epsilon_units);
      for (const std::size_t b : of_target[t]) {
        if (a == b) continue;
        const Operation& second = operations[b];
        std::int64_t lag = kNever;
        bool follows = true;
        for (const std::uint32_t i : second.moves) {
          const Move& m = p.moves[i];
          if (banned[m.action] || reachable[m.from]) {
            follows = false;
            break;
          }
          if (after[m.from] != kNever) lag = std::min(lag, after[m.from] + epsilon_units);
        }
        if (follows && lag != kNever) precedences.push_back({a, b, lag});
      }
      for (const ActionId h : first.job->holders) banned[h] = false;
    }
  }

  // Why a plan gives a schedule: let each job stand for one hold of its resource by its object,
  // chosen backwards along the orders (for a job with later ones, a hold before the earliest of
  // theirs chosen, which exists because the order holds for any hold of a later resource). Then
  // each later job starts at least its lag after the earlier, every hold starts after its
  // release, lasts its processing and leaves its tail, and holds of one resource by different
  // objects are apart: the constraints below, with the plan's makespan.
  z3::context context;
  z3::solver solver(context);
  const z3::expr makespan = context.int_const("makespan");
  std::vector<z3::expr> start;
  for (std::size_t i = 0; i < operations.size(); ++i) {
    const ResourceJob& job = *operations[i].job;
    start.push_back(context.int_const(("s" + std::to_string(i)).c_str()));
    solver.add(start[i] >= context.int_val(job.release));
    solver.add(makespan >= start[i] + context.int_val(job.processing + job.tail));
  }
  for (const std::vector<std::size_t>& ops : of_machine) {
    for (std::size_t x = 0; x < ops.size(); ++x) {
      for (std::size_t y = x + 1; y < ops.size(); ++y) {
        const std::size_t i = ops[x];
        const std::size_t j = ops[y];
        const z3::expr i_first = start[j] >= start[i] + context.int_val(operations[i].job->processing + epsilon_units);
        const z3::expr j_first = start[i] >= start[j] + context.int_val(operations[j].job->processing + epsilon_units);
        solver.add(i_first || j_first);
      }
    }
  }
  for (const Precedence& p : precedences) solver.add(start[p.after] >= start[p.before] + context.int_val(p.lag));

  auto left = [&] { return seconds - std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(); };
  auto check = [&](std::optional<std::int64_t> bound) {
    const double remaining = left();
    if (remaining <= 0) return z3::unknown;
    z3::params params(context);
    params.set("timeout", static_cast<unsigned>(std::max(1.0, remaining * 1000)));
    solver.set(params);
    if (!bound) return solver.check();
    z3::expr_vector assumptions(context);
    const z3::expr guard = context.bool_const(("at_most_" + std::to_string(*bound)).c_str());
    solver.add(z3::implies(guard, makespan <= context.int_val(*bound)));
    assumptions.push_back(guard);
    return solver.check(assumptions);
  };
  auto model_makespan = [&] { return solver.get_model().eval(makespan, true).get_numeral_int64(); };
  // A schedule of the relaxation first: without one, the precedences found are not to be trusted.
  if (check(std::nullopt) != z3::sat) return std::nullopt;
  std::int64_t high = std::min(at_most, model_makespan());  // the relaxation's optimum is at most this
  std::int64_t low = at_least;  // ... and at least this (a bound known)
  if (high <= low) return std::nullopt;
  // Nothing to gain where the bound known has a schedule (most small routes: one check, not a
  // bisection down to it).
  if (check(low) != z3::unsat) return std::nullopt;
  ++low;
  // Bisected: each makespan without a schedule makes the one above it a bound.
  while (low < high) {
    const std::int64_t ask = low + (high - low) / 2;
    const z3::check_result r = check(ask);
    if (r == z3::unknown) break;
    if (r == z3::unsat) {
      low = ask + 1;
    } else {
      high = std::min(high, model_makespan());
    }
  }
  if (low <= at_least) return std::nullopt;
  return JobShopBound{low, operations.size(), table.machines.size(), precedences.size(), low == high};
}

}  // namespace dartplan::solve
