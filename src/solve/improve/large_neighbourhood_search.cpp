#include "large_neighbourhood_search.hpp"

#include <algorithm>

#include "../search/interleaved_planner.hpp"
#include "../smt/plan_extraction.hpp"
#include "../smt/solver_session.hpp"
#include "dartplan/encodings/registry.hpp"

namespace dartplan::solve {

namespace {

// Whether the step is one of the fixed executions (a shared action may be both fixed and free).
bool is_fixed_step(const std::vector<encodings::FixedExecution>& fixed, const TimedStep& step) {
  return std::any_of(fixed.begin(), fixed.end(),
                     [&](const encodings::FixedExecution& f) { return f.action == step.action && f.start == step.start; });
}

}  // namespace

LargeNeighbourhoodSearch::Result LargeNeighbourhoodSearch::unknown(const SolverSession& session) {
  return session.unknown_reason() == StopReason::kMemoryLimit ? Result::kOutOfMemory : Result::kUnknown;
}

LargeNeighbourhoodSearch::LargeNeighbourhoodSearch(const ground::GroundTask& task, const SolveOptions& options,
                                                   z3::context& context, const Deadline& deadline, Incumbent& incumbent,
                                                   SolveObserver& observer, encodings::EncodingOptions base)
    : task_(task), options_(options), context_(context), deadline_(deadline), incumbent_(incumbent), observer_(observer),
      base_(std::move(base)), neighbourhoods_(task) {
  for (const encodings::EncodingInfo& info : encodings::registered_encodings()) {
    if (!info.capabilities.fixed_executions) continue;
    try {
      encodings::require_supported(info, task);
    } catch (const encodings::UnsupportedTask&) {
      continue;
    }
    encoding_ = &info;
    break;
  }
}

bool LargeNeighbourhoodSearch::applicable() const {
  return encoding_ != nullptr && neighbourhoods_.groups() >= 2 && incumbent_.best().has_value();
}

std::pair<std::int64_t, std::int64_t> LargeNeighbourhoodSearch::score(const TimedPlan& plan) const {
  const std::vector<std::optional<std::size_t>> owner = neighbourhoods_.owners(plan);
  std::vector<std::int64_t> finish(neighbourhoods_.groups(), 0);
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    if (owner[i]) finish[*owner[i]] = std::max(finish[*owner[i]], plan.steps[i].start + plan.steps[i].duration);
  }
  std::int64_t sum = 0;
  for (const std::int64_t f : finish) sum += f;
  return {plan.makespan, sum};
}

std::optional<Stop> LargeNeighbourhoodSearch::adopt(TimedPlan plan, const std::string& what, SeedSource source) {
  // A seed, not the solver's own plan: the horizon loop's "no shorter plan with K steps" is
  // about plans its encoding finds at K steps.
  if (auto problem = incumbent_.offer_seed(plan, source)) {
    return Stop::rejected("a plan of large-neighbourhood search (" + what + "): " + *problem);
  }
  set_current(std::move(plan));
  return std::nullopt;
}

void LargeNeighbourhoodSearch::set_current(TimedPlan plan) {
  current_ = std::move(plan);
  current_score_ = score(current_);
}

LargeNeighbourhoodSearch::Result LargeNeighbourhoodSearch::repair(const std::set<std::size_t>& neighbourhood,
                                                                  std::optional<Stop>& rejected) {
  if (!weave_basis_) weave_basis_.emplace(task_, neighbourhoods_.goal_groups(), base_.epsilon_units);
  const std::vector<std::optional<std::size_t>> owner = neighbourhoods_.owners(current_);
  std::vector<TimedStep> kept;
  for (std::size_t i = 0; i < current_.steps.size(); ++i) {
    if (!owner[i] || neighbourhood.count(*owner[i]) == 0) kept.push_back(current_.steps[i]);
  }
  std::vector<std::size_t> order(neighbourhood.begin(), neighbourhood.end());
  std::shuffle(order.begin(), order.end(), random_);
  constexpr double kRepairSeconds = 0.25;
  const search::InterleaveLimits limits{std::min(kRepairSeconds, std::max(0.0, deadline_.remaining())), 5000,
                                        &deadline_.interrupt_flag()};
  // Every goal group, so that the goals of those kept (and of atoms without arguments) stay required.
  std::optional<TimedPlan> repaired = search::repaired_plan(*weave_basis_, neighbourhoods_.goal_groups(), kept, order, limits);
  if (!repaired || score(*repaired) >= current_score_) return Result::kNoBetter;
  rejected = adopt(std::move(*repaired), "repair of " + describe(order), SeedSource::kNeighbourhoodRepair);
  return Result::kImproved;
}

std::optional<Stop> LargeNeighbourhoodSearch::repair_until_stalled(std::size_t stall, double until) {
  // Repairs weave groups into a timeline, which holds atoms only (numeric tasks get Z3 alone).
  if (!search::interleavable(task_)) return std::nullopt;
  constexpr std::size_t kMaxRepairSize = 4;
  const std::size_t largest = std::min(kMaxRepairSize, neighbourhoods_.groups());
  std::optional<Stop> rejected;
  for (std::size_t failed = 0; failed < stall && deadline_.elapsed() < until && !deadline_.passed();) {
    const std::size_t size = 1 + random_() % largest;
    const Result result = repair(neighbourhoods_.choose(current_, size, random_), rejected);
    if (rejected) return rejected;
    failed = result == Result::kImproved ? 0 : failed + 1;
  }
  return std::nullopt;
}

std::string LargeNeighbourhoodSearch::describe(const std::vector<std::size_t>& groups) const {
  std::string text;
  for (const std::size_t g : groups) {
    text += (text.empty() ? "" : " ") + task_.problem->objects[neighbourhoods_.objects()[g].index()].name;
  }
  return text;
}

std::optional<Stop> LargeNeighbourhoodSearch::run(double until) {
  // A size starts with calls of 2 s; a call that times out doubles them (up to 16 s, then the
  // size shrinks); a neighbourhood that holds nothing a step better (improve()'s first ask) is
  // not tried again for this incumbent, and two of them in a row make the neighbourhoods bigger.
  constexpr double kFirstCallSeconds = 2;
  constexpr double kMaxCallSeconds = 16;
  const std::size_t groups = neighbourhoods_.groups();
  std::vector<double> call_seconds(groups + 1, kFirstCallSeconds);
  std::size_t size = 1;
  std::size_t no_better = 0;
  std::set<std::set<std::size_t>> tabu;  // holding nothing a step better than the incumbent
  // Cheap repairs first and between Z3 calls, for as long as they keep finding better.
  constexpr std::size_t kFirstStall = 200;
  constexpr std::size_t kLaterStall = 30;
  set_current(*incumbent_.best());
  // Repairs get at most a share of what is left at a time, so that Z3 gets its turns; a
  // share that kept nothing halves for the next round (on 6 x 6 routes they mostly fail).
  constexpr double kRepairShare = 0.25;
  constexpr double kLeastRepairShare = 0.02;
  double repair_share = kRepairShare;
  std::optional<Stop> rejected;
  for (bool first = true; deadline_.elapsed() < until && !deadline_.passed(); first = false) {
    const std::int64_t before = current_.makespan;
    const auto score_before = current_score_;
    const double repairs_until = deadline_.elapsed() + repair_share * (until - deadline_.elapsed());
    if (auto stop = repair_until_stalled(first ? kFirstStall : kLaterStall, repairs_until)) return stop;
    repair_share = current_score_ < score_before ? kRepairShare : std::max(kLeastRepairShare, repair_share / 2);
    if (current_.makespan < before) tabu.clear();
    if (deadline_.elapsed() >= until || deadline_.passed()) break;
    std::optional<std::set<std::size_t>> neighbourhood;
    for (int attempt = 0; attempt < 20 && !neighbourhood; ++attempt) {
      std::set<std::size_t> candidate = neighbourhoods_.choose(current_, size, random_);
      if (tabu.count(candidate) == 0) neighbourhood = std::move(candidate);
    }
    if (!neighbourhood) {
      if (size == groups) break;  // no neighbourhood of any size holds a step better
      ++size;
      continue;
    }
    const double seconds = std::min(call_seconds[size], until - deadline_.elapsed());
    const Result result = improve(*neighbourhood, seconds, rejected);
    if (rejected) return rejected;
    if (result == Result::kOutOfMemory) break;  // a smaller call would not fit either; the horizon loop says so
    if (result == Result::kImproved) {
      tabu.clear();
      no_better = 0;
    } else if (result == Result::kUnknown) {
      if (call_seconds[size] < kMaxCallSeconds) {
        call_seconds[size] *= 2;
      } else if (size > 1) {
        --size;
      }
    } else {
      tabu.insert(*neighbourhood);
      if (++no_better >= 2 && size < groups) {
        ++size;
        no_better = 0;
      }
    }
  }
  return std::nullopt;
}

void LargeNeighbourhoodSearch::split(const TimedPlan& plan, const std::set<std::size_t>& neighbourhood,
                                     encodings::EncodingOptions& options, std::vector<encodings::PlannedAction>& freed,
                                     std::int64_t& fixed_end, std::int64_t& freed_end) const {
  const std::vector<std::optional<std::size_t>> owner = neighbourhoods_.owners(plan);
  options.free_actions.assign(task_.actions.size(), false);
  for (const ground::ActionId a : task_.actions.ids()) options.free_actions[a] = neighbourhoods_.usable(a, neighbourhood);
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const TimedStep& step = plan.steps[i];
    if (owner[i] && neighbourhood.count(*owner[i]) != 0) {
      freed.push_back({step.action, step.start, step.duration});
      freed_end = std::max(freed_end, step.start + step.duration);
    } else {
      options.fixed.push_back({step.action, step.start, step.duration});
      fixed_end = std::max(fixed_end, step.start + step.duration);
    }
  }
}

LargeNeighbourhoodSearch::Result LargeNeighbourhoodSearch::improve(const std::set<std::size_t>& neighbourhood,
                                                                   double seconds, std::optional<Stop>& rejected) {
  const TimedPlan plan = current_;
  encodings::EncodingOptions options = base_;
  std::vector<encodings::PlannedAction> freed;
  std::int64_t fixed_end = 0;
  std::int64_t freed_end = 0;
  split(plan, neighbourhood, options, freed, fixed_end, freed_end);
  const double call_start = deadline_.elapsed();
  SolverSession session(context_, options_, deadline_, incumbent_.stats().checks);
  const std::unique_ptr<encodings::Encoding> encoding =
      encodings::make_encoding(encoding_->name, task_, context_, session.solver(), options);
  encoding->add_step();
  std::optional<z3::expr_vector> warm;
  if (encoding_->capabilities.warm_start) warm = encoding->plan_literals(freed);  // adds copies for repeats
  const z3::expr horizon = encoding->horizon_literal();
  // The makespan may not grow; the freed part is asked to end earlier. Where it ends last and
  // the fixed part earlier, that lowers the makespan; where not, it leaves room for the groups
  // that do end last, in a later neighbourhood.
  const z3::expr keep = session.guard(encoding->makespan() <= context_.int_val(plan.makespan), "keep");
  const std::string what = describe({neighbourhood.begin(), neighbourhood.end()}) + (freed_end < plan.makespan ? " (making room)" : "");
  if (warm) {
    // The incumbent as the first model: Z3's saved phases then start the search from it.
    z3::expr_vector assumptions = *warm;
    assumptions.push_back(horizon);
    const z3::check_result r = session.check(assumptions, seconds);
    if (r != z3::sat) {
      observer_.on_neighbourhood(what + " from the current plan", plan.makespan, session.describe(r), deadline_.elapsed());
      return unknown(session);
    }
  }
  // Down from its end now towards what the freed part cannot beat (the lower bound where it
  // ends last): the first check asks for a step of 1/64 of that gap, each plan found doubles
  // the step, and the first step without one is bisected. Asking for any improvement first
  // gave plans an ε better, call after call (830.149, 830.148, ... on a 6 x 6 route), each
  // followed by a midpoint that timed out.
  std::int64_t low = freed_end == plan.makespan ? std::max(fixed_end, incumbent_.lower_bound().value_or(0)) : 0;
  std::int64_t best = freed_end;
  std::int64_t stride = std::max<std::int64_t>(1, (best - low) / 64);
  bool galloping = true;
  Result result = Result::kNoBetter;
  while (low < best) {
    const std::int64_t ask = galloping ? std::max(low, best - stride) : low + (best - 1 - low) / 2;
    z3::expr_vector assumptions(context_);
    assumptions.push_back(horizon);
    assumptions.push_back(keep);
    assumptions.push_back(session.guard(encoding->free_makespan() <= context_.int_val(ask), "bound"));
    const double left = seconds - (deadline_.elapsed() - call_start);
    if (left <= 0) return result == Result::kImproved ? result : Result::kUnknown;
    const z3::check_result r = session.check(assumptions, left);
    observer_.on_neighbourhood(what, ask, session.describe(r), deadline_.elapsed());
    if (r == z3::unknown) return result == Result::kImproved ? result : unknown(session);
    if (r == z3::unsat) {
      if (result == Result::kNoBetter) return result;  // nothing a step better in it
      low = ask + 1;
      galloping = false;
      continue;
    }
    TimedPlan better = extract_plan(task_, session.solver().get_model(), *encoding);
    std::int64_t end = 0;
    for (const TimedStep& step : better.steps) {
      if (neighbourhoods_.usable(step.action, neighbourhood) && !is_fixed_step(options.fixed, step)) {
        end = std::max(end, step.start + step.duration);
      }
    }
    rejected = adopt(std::move(better), what, SeedSource::kNeighbourhoodSolver);
    if (rejected) return result;
    result = Result::kImproved;
    best = std::min(ask, end);
    stride *= 2;
  }
  return result;
}

}  // namespace dartplan::solve
