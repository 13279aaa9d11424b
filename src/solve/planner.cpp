#include "dartplan/solve/planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>

#include "dartplan/alarm.hpp"
#include "dartplan/solve/lower_bound.hpp"
#include "dartplan/solve/sequential_search.hpp"

namespace dartplan::solve {

const char* to_string(MakespanStatus status) {
  switch (status) {
    case MakespanStatus::kOptimal: return "optimal";
    case MakespanStatus::kOptimalForHorizon: return "optimal for horizon";
    case MakespanStatus::kBestFound: return "best found";
  }
  return "?";
}

namespace {

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

std::shared_ptr<z3::context> Planner::make_context(const SolveOptions& options) {
  // The high watermark makes Z3 give up (unknown) when it is reached; memory_max_size would
  // make it throw from deep inside, which crashes Z3 4.8.
  if (options.memory_limit_mb) z3::set_param("memory_high_watermark", static_cast<int>(*options.memory_limit_mb));
  // Z3's older simplex solver is about twice as fast as the default on these difference
  // constraints (measured on p100). On the causal encoding's largest formulas it can ignore its
  // timeout and interrupts (the CLI enforces the time limit then). The difference-logic solver
  // keeps to them, but it answered `incomplete` on the step encodings and returned a model
  // violating the goal constraints on the causal one (IPC turn-and-open 1, caught by
  // validation), so none of its answers are trusted.
  z3::set_param("smt.arith.solver", 2);
  if (const char* extra = std::getenv("DARTPLAN_Z3_PARAM")) {  // "name=value", for experiments
    const std::string param(extra);
    const auto eq = param.find('=');
    if (eq != std::string::npos) z3::set_param(param.substr(0, eq).c_str(), param.substr(eq + 1).c_str());
  }
  return std::make_shared<z3::context>();
}

namespace {

bool holds_initially(const ground::GroundTask& task, const ground::Conjunction& c) {
  std::vector<bool> initial(task.atoms.size(), false);
  for (const ground::AtomId a : task.initial_atoms) initial[a.index()] = true;
  return std::all_of(c.literals.begin(), c.literals.end(),
                     [&](const ground::Literal& l) { return initial[l.atom.index()] == l.positive; });
}

std::string check_text(z3::check_result r) {
  switch (r) {
    case z3::sat: return "sat";
    case z3::unsat: return "unsat";
    case z3::unknown: break;
  }
  return "unknown";
}

}  // namespace

Planner::Planner(const ground::GroundTask& task, SolveOptions options, SolveObserver& observer, PlanChecker checker,
                 std::shared_ptr<z3::context> context)
    : task_(task), options_(std::move(options)), observer_(observer), checker_(std::move(checker)),
      context_(context ? std::move(context) : make_context(options_)) {}

void Planner::interrupt() {
  interrupted_ = true;
  context_->interrupt();
}

double Planner::elapsed() const { return now_seconds() - started_; }

bool Planner::out_of_time() const { return interrupted_ || elapsed() >= options_.time_limit_seconds; }

z3::check_result Planner::check(z3::solver& solver, const z3::expr_vector& assumptions, double at_most_seconds) {
  // Z3's timeout is per check. Updating solver parameters is not free (small parts make many
  // quick checks), so it is changed only when it is a second off: a check overruns the time
  // limit by at most that.
  const double remaining_ms =
      std::clamp(std::min(options_.time_limit_seconds - elapsed(), at_most_seconds) * 1000.0, 1.0, 4.0e9);
  if (timeout_ms_ == 0 || std::abs(remaining_ms - static_cast<double>(timeout_ms_)) > 1000.0) {
    timeout_ms_ = static_cast<unsigned>(remaining_ms);
    z3::params params(*context_);
    params.set("timeout", timeout_ms_);
    // SIGINT is ours (the CLI prints the best plan so far), not Z3's own Ctrl-C handler's.
    params.set("ctrl_c", false);
    solver.set(params);
  }
  ++result_.stats.checks;
  const z3::check_result r = solver.check(assumptions);
  if (!options_.dump_smt2.empty()) dump(solver, assumptions);
  last_unknown_ = r == z3::unknown ? solver.reason_unknown() : std::string();
  return r;
}

void Planner::dump(z3::solver& solver, const z3::expr_vector& assumptions) const {
  z3::solver copy(*context_);
  for (const z3::expr& e : solver.assertions()) copy.add(e);
  for (const z3::expr& e : assumptions) copy.add(e);
  std::ofstream(options_.dump_smt2) << copy.to_smt2();
}

TimedPlan Planner::extract(const z3::model& model, const encodings::Encoding& encoding) const {
  std::vector<encodings::ScheduledHappening> schedule = encoding.schedule(model);
  std::stable_sort(schedule.begin(), schedule.end(), [](const auto& a, const auto& b) { return a.step < b.step; });
  TimedPlan plan;
  std::map<std::uint32_t, std::int64_t> open;  // durative action -> start time of its open execution
  for (const encodings::ScheduledHappening& s : schedule) {
    const ground::Happening& h = task_.happening(s.happening);
    plan.makespan = std::max(plan.makespan, s.time);
    switch (h.kind) {
      case ground::Happening::Kind::kInstant: plan.steps.push_back({h.action, s.time, 0}); break;
      case ground::Happening::Kind::kStart: open[h.action.value] = s.time; break;
      case ground::Happening::Kind::kEnd: {
        const std::int64_t start = open.at(h.action.value);
        open.erase(h.action.value);
        plan.steps.push_back({h.action, start, s.time - start});
        break;
      }
    }
  }
  std::sort(plan.steps.begin(), plan.steps.end(), [&](const TimedStep& a, const TimedStep& b) {
    if (a.start != b.start) return a.start < b.start;
    return ground::action_name(task_, task_.action(a.action)) < ground::action_name(task_, task_.action(b.action));
  });
  return plan;
}

SolveResult Planner::solve() {
  started_ = now_seconds();
  result_ = {};
  // Z3 does not always look at its timeout (a large formula's first check overran a 60 s limit
  // by 90 s): at the limit an alarm interrupts it.
  std::atomic<bool> overran{false};
  try {
    const Alarm alarm(options_.time_limit_seconds, [&] {
      overran = true;
      context_->interrupt();
    });
    return search();
  } catch (const z3::exception&) {
    // After an interrupt, Z3 calls may fail ("canceled", "no current model"): keep what we have.
    if (!interrupted_ && !overran) throw;
    if (result_.outcome != Outcome::kPlan) result_.outcome = Outcome::kNoPlan;
    result_.status = MakespanStatus::kBestFound;
    const char* why = interrupted_ ? "interrupted" : "time limit";
    result_.reason = result_.outcome == Outcome::kPlan ? why : std::string(why) + " before a plan was found";
    prefer_searched_plan();
    result_.stats.seconds = elapsed();
    return result_;
  }
}

void Planner::check_against_bound(const TimedPlan& plan) const {
  if (result_.lower_bound && plan.makespan < *result_.lower_bound) {
    throw std::logic_error("a validated plan of makespan " + units_text(plan.makespan) +
                           " is shorter than the lower bound " + units_text(*result_.lower_bound) +
                           ": the bound is wrong");
  }
}

void Planner::prefer_searched_plan() {
  if (!searched_) return;
  if (result_.outcome == Outcome::kPlan && result_.plan.makespan <= searched_->makespan) return;
  if (result_.outcome != Outcome::kPlan && result_.outcome != Outcome::kNoPlan) return;
  const bool had_plan = result_.outcome == Outcome::kPlan;
  result_.plan = *searched_;
  result_.outcome = Outcome::kPlan;
  result_.status = MakespanStatus::kBestFound;
  result_.stats.horizon = 0;
  result_.reason = "the sequential search's plan (" +
                   std::string(had_plan ? "shorter than the solver's" : "the solver found none") + "); " + result_.reason;
}

SolveResult Planner::search() {
  auto finish = [&](Outcome outcome, std::string reason) {
    result_.outcome = outcome;
    result_.reason = std::move(reason);
    prefer_searched_plan();
    result_.stats.seconds = elapsed();
    return result_;
  };
  if (!task_.solvable_in_relaxation()) {
    std::string atoms;
    for (const ground::GroundAtom& atom : task_.unreachable_goal_atoms) atoms += " " + ground::atom_name(task_, atom);
    return finish(Outcome::kUnsolvable, "the goal is unreachable even ignoring delete effects; unreachable goal atoms:" + atoms);
  }
  const std::int64_t epsilon_units =
      std::max<std::int64_t>(1, (options_.epsilon * Rational(kUnitsPerSecond)).ceil_int().value_or(1));
  // The bounds read negative conditions through complement atoms.
  const std::optional<ground::GroundTask> complemented = complement_negations(task_);
  const ground::GroundTask& relaxed = complemented ? *complemented : task_;
  EarliestTimes earliest = earliest_times(relaxed, epsilon_units);
  result_.lower_bound = makespan_lower_bound(relaxed, earliest);
  if (!result_.lower_bound) {
    return finish(Outcome::kUnsolvable, "the goal is unreachable once durations are taken into account");
  }
  // Pairs see what single atoms miss (a train rescued by an engine cannot also drive itself).
  if (const std::optional<PairBound> pairs = pair_lower_bound(relaxed, epsilon_units)) {
    if (!pairs->makespan) {
      std::string why = "no state can hold all of the goal";
      if (pairs->never_together) {
        // A complement atom (past the task's own) stands for the atom's absence.
        auto name = [&](ground::AtomId a) {
          const std::string atom = ground::atom_name(relaxed, relaxed.atom(a));
          return a.index() < task_.atoms.size() ? atom : "(not " + atom + ")";
        };
        why = "the goal atoms " + name(pairs->never_together->first) + " and " + name(pairs->never_together->second) +
              " can never hold together";
      }
      return finish(Outcome::kUnsolvable, why + " (temporal h2, deletes counted)");
    }
    result_.lower_bound = std::max(*result_.lower_bound, *pairs->makespan);
    for (std::size_t h = 0; h < earliest.happenings.size(); ++h) {
      earliest.happenings[h] = std::max(earliest.happenings[h], pairs->happenings[h]);
    }
  }
  const encodings::EncodingOptions encoding_options{epsilon_units, earliest.happenings};
  for (const ground::Conjunction& disjunct : task_.goal) {
    if (holds_initially(task_, disjunct)) {
      result_.status = MakespanStatus::kOptimal;
      return finish(Outcome::kPlan, "the goal holds initially");
    }
  }

  // A quick sequential search first. Where its plan meets the lower bound it is optimal and no
  // formula is needed (the published railway instances' parts, mostly); otherwise it is the
  // answer if the solver finds nothing better, and the encodings that accept a plan start from it.
  if (options_.search_first && !options_.horizon) {
    // A tenth of the time, but at least a quarter of it up to 5 s: on routes the search's plan is
    // often the answer, and its first phase (all goals at once) needs about 2.5 s for 8 x 8.
    const double limit = options_.time_limit_seconds;
    const double budget = std::min(30.0, std::max(limit / 10, std::min(limit / 4, 5.0)));
    const SequentialSearchLimits limits{budget, 2'000'000, &interrupted_};
    if (const auto actions = find_sequential_plan(task_, limits)) {
      TimedPlan seed = earliest_schedule(task_, *actions, epsilon_units);
      const std::string problem = checker_(seed);
      if (!problem.empty()) return finish(Outcome::kRejectedPlan, "the plan of the sequential search: " + problem);
      check_against_bound(seed);
      observer_.on_plan(seed, 0);
      if (seed.makespan == *result_.lower_bound) {
        result_.plan = std::move(seed);
        result_.status = MakespanStatus::kOptimal;
        return finish(Outcome::kPlan, "the sequential search's plan meets the lower bound");
      }
      searched_ = std::move(seed);
    }
  }

  // At least as many steps as the relaxed layer of the goal's atoms.
  std::size_t first = SIZE_MAX;
  for (const ground::Conjunction& disjunct : task_.goal) {
    std::size_t layers = 1;
    for (const ground::Literal& l : disjunct.literals) {
      if (l.positive) layers = std::max<std::size_t>(layers, task_.atom(l.atom).layer);
    }
    first = std::min(first, layers);
  }
  z3::solver solver(*context_, z3::solver::simple());
  const std::unique_ptr<encodings::Encoding> encoding =
      encodings::make_encoding(options_.encoding, task_, *context_, solver, encoding_options);
  first = options_.horizon ? *options_.horizon : encoding->first_horizon(first);
  observer_.on_start(result_.lower_bound, first);
  while (encoding->steps() < first) encoding->add_step();

  bool have_plan = false;
  std::size_t bounds = 0;
  // A found plan: validate it as printed, keep it, and say whether it meets the lower bound.
  auto accept = [&](const z3::model& model) {
    TimedPlan plan = extract(model, *encoding);
    const std::string problem = checker_(plan);
    if (!problem.empty()) return std::optional<std::string>(problem);
    check_against_bound(plan);
    // A warm-started model may place actions the given plan lacks after its end: keep the better.
    if (have_plan && plan.makespan > result_.plan.makespan) return std::optional<std::string>();
    result_.plan = std::move(plan);
    result_.outcome = Outcome::kPlan;
    result_.stats.horizon = encoding->steps();
    result_.stats.size = encoding->size();
    have_plan = true;
    observer_.on_plan(result_.plan, encoding->steps());
    return std::optional<std::string>();
  };
  auto bound_literal = [&](std::int64_t at_most) {
    const z3::expr literal = context_->bool_const(("bound_" + std::to_string(++bounds)).c_str());
    solver.add(z3::implies(literal, encoding->makespan() <= context_->int_val(at_most)));
    return literal;
  };
  // The solver does not care how many actions a plan has; a plan that repeats a ground action
  // (a turnout thrown and thrown back) usually carries useless ones. Ask for fewer actions at
  // the same makespan until none are left to drop. Returns an error if a plan fails validation.
  auto drop_useless_actions = [&](const z3::expr& horizon) -> std::optional<std::string> {
    for (;;) {
      std::set<std::uint32_t> distinct;
      for (const TimedStep& step : result_.plan.steps) distinct.insert(step.action.value);
      if (distinct.size() == result_.plan.steps.size() || out_of_time()) return std::nullopt;
      const z3::expr fewer = context_->bool_const(("fewer_" + std::to_string(++bounds)).c_str());
      solver.add(z3::implies(fewer, encoding->at_most_actions(result_.plan.steps.size() - 1)));
      z3::expr_vector assumptions(*context_);
      assumptions.push_back(horizon);
      assumptions.push_back(bound_literal(result_.plan.makespan));
      assumptions.push_back(fewer);
      if (check(solver, assumptions) != z3::sat) return std::nullopt;
      if (auto problem = accept(solver.get_model())) return problem;
    }
  };

  // Where the encoding can start from a given plan, the search's plan is the first answer, and
  // (assumed once) a model from which the solver's search goes on.
  std::optional<z3::expr_vector> warm_start;
  if (searched_ && encoding->plan_literals({})) {
    result_.plan = *searched_;
    result_.outcome = Outcome::kPlan;
    have_plan = true;
    std::vector<encodings::PlannedAction> planned;
    for (const TimedStep& step : result_.plan.steps) planned.push_back({step.action, step.start});
    warm_start = encoding->plan_literals(planned);
  }

  bool tried_lower_bound = false;
  bool bisect_now = false;  // the warm start gave this horizon's first plan
  for (;;) {
    if (out_of_time()) break;
    const z3::expr horizon = encoding->horizon_literal();
    observer_.on_encoded(encoding->steps(), encoding->size(), elapsed());
    result_.stats.size = encoding->size();  // also when the plan is the sequential search's
    z3::expr_vector assumptions(*context_);
    assumptions.push_back(horizon);
    // Propagating a large assumed plan takes long (routes, 8 loops x 8 trains: 217 k assertions,
    // no answer in a minute; 94 k took 14 s): beyond this size the plan is only the first answer.
    constexpr std::size_t kWarmStartMaxAssertions = 150'000;
    if (warm_start && encoding->size().assertions > kWarmStartMaxAssertions) {
      observer_.on_check(encoding->steps(), std::nullopt, "warm start skipped (formula too large)", encoding->size(), elapsed());
      warm_start.reset();
    }
    if (warm_start) {
      for (const z3::expr& l : *warm_start) assumptions.push_back(l);
      const z3::check_result w = check(solver, assumptions);
      observer_.on_check(encoding->steps(), std::nullopt, "warm start: " + check_text(w), encoding->size(), elapsed());
      if (w == z3::sat) {
        if (auto problem = accept(solver.get_model())) return finish(Outcome::kRejectedPlan, *problem);
        bisect_now = true;
      }
      warm_start.reset();
      assumptions.resize(1);
    }
    std::int64_t proven_below = *result_.lower_bound;  // at this horizon, no plan has a smaller makespan
    if (encoding->steps() == first && !tried_lower_bound) {
      tried_lower_bound = true;
      // Optimistically ask for the lower bound first, at the first horizon: where it is tight
      // (the published instances, mostly) one check finds the plan and proves it optimal.
      // Later horizons skip it: there an unsatisfiable bound only doubles the work.
      // It gets a tenth of the time: where the bound is loose, proving it so can cost more than
      // finding a plan (routes through passing loops).
      assumptions.push_back(bound_literal(*result_.lower_bound));
      const z3::check_result o = check(solver, assumptions, options_.time_limit_seconds / 10);
      observer_.on_check(encoding->steps(), *result_.lower_bound,
                         check_text(o) + (last_unknown_.empty() ? "" : " (" + last_unknown_ + ")"), encoding->size(),
                         elapsed());
      if (o == z3::unknown && out_of_time()) break;
      if (o == z3::sat) {
        if (auto problem = accept(solver.get_model())) return finish(Outcome::kRejectedPlan, *problem);
        if (auto problem = drop_useless_actions(horizon)) return finish(Outcome::kRejectedPlan, *problem);
        result_.status = MakespanStatus::kOptimal;
        return finish(Outcome::kPlan, "the makespan equals the lower bound");
      }
      if (o == z3::unsat) proven_below = *result_.lower_bound + 1;
      assumptions.resize(1);
    }
    if (have_plan) assumptions.push_back(bound_literal(result_.plan.makespan - 1));
    // After a warm start the model is the given plan: asking for just below it first costs more
    // than bisecting at once (measured on routes through passing loops).
    const bool warm = bisect_now;
    bisect_now = false;
    const z3::check_result r = warm ? z3::sat : check(solver, assumptions);
    if (!warm) {
      observer_.on_check(encoding->steps(), have_plan ? std::optional<std::int64_t>(result_.plan.makespan - 1) : std::nullopt,
                         check_text(r) + (last_unknown_.empty() ? "" : " (" + last_unknown_ + ")"), encoding->size(), elapsed());
    }
    if (r == z3::unknown) break;
    if (r == z3::sat) {
      if (!warm) {
        if (auto problem = accept(solver.get_model())) return finish(Outcome::kRejectedPlan, *problem);
      }
      // Tighten at this horizon by bisection between what is proven impossible and the best
      // plan: each check asks for a makespan at most `mid`.
      for (;;) {
        if (result_.plan.makespan <= proven_below) {
          if (auto problem = drop_useless_actions(horizon)) return finish(Outcome::kRejectedPlan, *problem);
          if (result_.plan.makespan == *result_.lower_bound) {
            result_.status = MakespanStatus::kOptimal;
            return finish(Outcome::kPlan, "the makespan equals the lower bound");
          }
          result_.stats.proven_horizon = encoding->steps();
          break;
        }
        if (out_of_time()) return finish(Outcome::kPlan, interrupted_ ? "interrupted" : "time limit");
        const std::int64_t mid = proven_below + (result_.plan.makespan - 1 - proven_below) / 2;
        assumptions.resize(1);
        assumptions.push_back(bound_literal(mid));
        const z3::check_result t = check(solver, assumptions);
        observer_.on_check(encoding->steps(), mid, check_text(t) + (last_unknown_.empty() ? "" : " (" + last_unknown_ + ")"),
                           encoding->size(), elapsed());
        if (t == z3::unknown) {
          return finish(Outcome::kPlan, interrupted_ ? "interrupted" : out_of_time() ? "time limit" : "stopped: " + last_unknown_);
        }
        if (t == z3::unsat) {
          proven_below = mid + 1;
          continue;
        }
        if (auto problem = accept(solver.get_model())) return finish(Outcome::kRejectedPlan, *problem);
      }
      result_.status = MakespanStatus::kOptimalForHorizon;
      if (!options_.anytime || options_.horizon) {
        return finish(Outcome::kPlan, "no shorter plan with " + std::to_string(encoding->steps()) + " steps");
      }
    } else if (have_plan) {
      // No shorter plan at this horizon than the one found at a smaller one or by the search.
      result_.stats.proven_horizon = encoding->steps();
      result_.status = MakespanStatus::kOptimalForHorizon;
      if (!options_.anytime || options_.horizon) {
        return finish(Outcome::kPlan, "no shorter plan with " + std::to_string(encoding->steps()) + " steps");
      }
    } else if (options_.horizon) {
      return finish(Outcome::kNoPlan, "no plan with " + std::to_string(encoding->steps()) + " steps");
    }
    if (encoding->steps() >= options_.max_horizon) break;
    encoding->add_step();
  }
  const std::string why = interrupted_ ? "interrupted" : out_of_time() || last_unknown_ == "canceled" || last_unknown_ == "timeout"
                                                             ? "time limit"
                                                             : last_unknown_;
  if (have_plan) return finish(Outcome::kPlan, "stopped: " + why);
  return finish(Outcome::kNoPlan, "no plan found (" + std::to_string(encoding->steps()) + " steps tried; " + why + ")");
}

}  // namespace dartplan::solve
