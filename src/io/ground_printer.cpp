#include "dartplan/io/ground_printer.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace dartplan::io {

using ground::Conjunction;
using ground::EffectList;
using ground::GroundExpr;
using ground::GroundTask;

std::string exact_text(const Rational& value) {
  for (int places = 0; places <= 3; ++places) {
    const std::string text = value.to_decimal(places);
    if (Rational::parse_decimal(text) == value) return text;
  }
  return value.to_decimal(3) + " (" + value.numerator() + "/" + value.denominator() + ")";
}

namespace {

std::string expr_text(const GroundTask& task, const GroundExpr& e) {
  switch (e.kind) {
    case GroundExpr::Kind::kConstant: return exact_text(e.constant);
    case GroundExpr::Kind::kFluent: return ground::fluent_name(task, task.fluent(e.fluent));
    case GroundExpr::Kind::kDuration: return "?duration";
    case GroundExpr::Kind::kTotalTime: return "total-time";
    default: break;
  }
  const char* op = "-";
  switch (e.kind) {
    case GroundExpr::Kind::kAdd: op = "+"; break;
    case GroundExpr::Kind::kMultiply: op = "*"; break;
    case GroundExpr::Kind::kDivide: op = "/"; break;
    default: break;
  }
  std::string text = std::string("(") + op;
  for (const GroundExpr& arg : e.args) text += " " + expr_text(task, arg);
  return text + ")";
}

std::string literal_text(const GroundTask& task, const ground::Literal& l) {
  const std::string atom = ground::atom_name(task, task.atom(l.atom));
  return l.positive ? atom : "(not " + atom + ")";
}

std::string conjunction_text(const GroundTask& task, const Conjunction& c) {
  std::string text;
  for (const ground::Literal& l : c.literals) text += (text.empty() ? "" : " ") + literal_text(task, l);
  for (const ground::NumericCondition& n : c.numeric) {
    text += (text.empty() ? "(" : " (") + std::string(pddl::to_string(n.comparison)) + " " +
            expr_text(task, n.lhs) + " " + expr_text(task, n.rhs) + ")";
  }
  return text;
}

std::string effects_text(const GroundTask& task, const EffectList& e) {
  std::string text;
  auto add = [&](const std::string& part) { text += (text.empty() ? "" : " ") + part; };
  for (const ground::AtomId a : e.adds) add(ground::atom_name(task, task.atom(a)));
  for (const ground::AtomId a : e.deletes) add("(not " + ground::atom_name(task, task.atom(a)) + ")");
  for (const ground::NumericEffect& n : e.numeric) {
    add(fmt::format("({} {} {})", pddl::to_string(n.op), ground::fluent_name(task, task.fluent(n.fluent)),
                    expr_text(task, n.value)));
  }
  return text;
}

void happening_text(const GroundTask& task, const ground::Happening& h, const char* label, std::string& out) {
  out += fmt::format("    {:<8} layer {}\n", label, h.layer);
  if (!h.condition.empty()) out += "      if      " + conjunction_text(task, h.condition) + "\n";
  if (!h.effects.empty()) out += "      then    " + effects_text(task, h.effects) + "\n";
  for (const ground::ConditionalEffect& c : h.conditional) {
    std::string when;
    if (!c.at_start.empty()) when += "at start " + conjunction_text(task, c.at_start) + " ";
    if (!c.over_all.empty()) when += "over all " + conjunction_text(task, c.over_all) + " ";
    if (!c.at_end.empty()) when += "at end " + conjunction_text(task, c.at_end) + " ";
    out += "      when    " + when + "then " + effects_text(task, c.effects) + "\n";
  }
}

std::string duration_text(const GroundTask& task, const ground::DurationBounds& d) {
  if (d.fixed()) return exact_text(*d.lower);
  std::string text = "[" + (d.lower ? exact_text(*d.lower) : std::string("0")) + ", " +
                     (d.upper ? exact_text(*d.upper) : std::string("inf")) + "]";
  for (const ground::StateDuration& s : d.by_state) {
    text += fmt::format(" ({} ?duration {}) at start", pddl::to_string(s.comparison), expr_text(task, s.value));
  }
  return text;
}

std::string megabytes(std::size_t bytes) { return fmt::format("{:.1f} MB", static_cast<double>(bytes) / 1e6); }

}  // namespace

std::string format_ground_task(const GroundTask& task) {
  std::string out;
  out += fmt::format("; ground task {} of domain {}\n", task.problem->name, task.domain->name);
  out += fmt::format("atoms ({}):\n", task.atoms.size());
  IdVector<ground::AtomId, bool> initial(task.atoms.size(), false);
  for (const ground::AtomId a : task.initial_atoms) initial[a] = true;
  for (const ground::AtomId a : task.atoms.ids()) {
    const ground::GroundAtom& atom = task.atom(a);
    out += fmt::format("  {:>6}  {}  {}{}\n", a.index(), ground::atom_name(task, atom),
                       atom.reachable() ? "layer " + std::to_string(atom.layer) : std::string("unreachable"),
                       initial[a] ? ", initial" : "");
  }
  out += fmt::format("fluents ({}):\n", task.fluents.size());
  for (const ground::FluentId id : task.fluents.ids()) {
    const ground::GroundFluent& f = task.fluent(id);
    out += fmt::format("  {:>6}  {} = {}\n", id.index(), ground::fluent_name(task, f),
                       f.initial ? exact_text(*f.initial) : std::string("undefined"));
  }
  out += fmt::format("actions ({}):\n", task.actions.size());
  for (const ground::GroundAction& action : task.actions) {
    out += "  " + ground::action_name(task, action);
    if (action.variant != 0) out += fmt::format("  variant {}", action.variant);
    if (action.durative) out += "  duration " + duration_text(task, action.duration);
    out += "\n";
    if (!action.durative) {
      happening_text(task, task.happening(action.start), "instant", out);
      continue;
    }
    happening_text(task, task.happening(action.start), "start", out);
    if (!action.invariant.empty()) out += "    over all  " + conjunction_text(task, action.invariant) + "\n";
    happening_text(task, task.happening(action.end), "end", out);
  }
  if (!task.timed_literals.empty()) {
    out += fmt::format("timed literals ({}):\n", task.timed_literals.size());
    for (const ground::TimedInitialLiteral& til : task.timed_literals) {
      out += "  at " + exact_text(til.time) + " " + literal_text(task, til.literal) + "\n";
    }
  }
  out += "goal:\n";
  for (std::size_t i = 0; i < task.goal.size(); ++i) {
    out += std::string(i == 0 ? "  " : "  or ") + conjunction_text(task, task.goal[i]) + "\n";
  }
  if (task.goal.empty()) out += "  unreachable\n";
  return out;
}

std::string format_grounding_stats(const GroundTask& task, const ground::GroundingStats& stats) {
  std::string out;
  std::size_t reachable = 0;
  for (const ground::GroundAtom& atom : task.atoms) reachable += atom.reachable() ? 1 : 0;
  auto line = [&](const std::string& label, const std::string& value) {
    out += fmt::format("{:<36}{}\n", label, value);
  };
  line("schemas", fmt::format("{} ({} variants after splitting disjunctions)", stats.schemas, stats.variants));
  line("static", fmt::format("{} predicates, {} functions, {} facts folded", stats.static_predicates,
                             stats.static_functions, stats.static_facts_folded));
  line("atoms", fmt::format("{} ({} reachable, {} initially true)", task.atoms.size(), reachable,
                            task.initial_atoms.size()));
  line("fluents", std::to_string(task.fluents.size()));
  line("ground actions",
       fmt::format("{} (made {}; dropped {} that cannot finish, {} that change nothing, {} subsumed variants)",
                   task.actions.size(), stats.instances_made, stats.dropped_unfinishable,
                   stats.dropped_without_effect, stats.dropped_subsumed));
  for (std::size_t s = 0; s < stats.actions_per_schema.size(); ++s) {
    line("  " + task.domain->actions[s].name, std::to_string(stats.actions_per_schema[s]));
  }
  line("happenings", std::to_string(task.happenings.size()));
  line("timed literals", std::to_string(task.timed_literals.size()));
  line("index entries", fmt::format("{} reads, {} adds, {} deletes, {} fluent reads, {} fluent writes",
                                    task.atom_readers.num_entries(), task.atom_adders.num_entries(),
                                    task.atom_deleters.num_entries(), task.fluent_readers.num_entries(),
                                    task.fluent_writers.num_entries()));
  line("relaxed layers", std::to_string(stats.relaxed_layers));
  if (task.solvable_in_relaxation()) {
    line("goal", fmt::format("reachable in the relaxation ({} disjunct{})", task.goal.size(),
                             task.goal.size() == 1 ? "" : "s"));
  } else {
    line("goal", "unreachable in the relaxation");
  }
  out += fmt::format("{:<22}{:>10}  {:>12}\n", "phase", "time", "peak memory");
  double total = 0;
  std::size_t peak = 0;
  for (const ground::GroundingPhase& phase : stats.phases) {
    out += fmt::format("  {:<20}{:>8.3f} s  {:>12}\n", phase.name, phase.seconds, megabytes(phase.peak_memory_bytes));
    total += phase.seconds;
    peak = std::max(peak, phase.peak_memory_bytes);
  }
  out += fmt::format("  {:<20}{:>8.3f} s  {:>12}\n", "total", total, megabytes(peak));
  return out;
}

}  // namespace dartplan::io
