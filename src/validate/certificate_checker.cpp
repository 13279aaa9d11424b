#include "dartplan/validate/certificate_checker.hpp"

#include <algorithm>
#include <cstring>
#include <numeric>
#include <optional>
#include <unordered_set>

#include "certificate_reader.hpp"

namespace dartplan::validate {

namespace {

using ground::ActionId;
using ground::AtomId;
using ground::Happening;
using Kind = ground::Happening::Kind;

constexpr std::uint32_t kNone = UINT32_MAX;

// Not a proof, and why: thrown by the checks, caught once.
struct NotProven {
  std::string reason;
};

// A snap action of the task: a happening, or a timed literal (which may happen at any time
// here: an over-approximation).
struct Snap {
  std::string name;
  Kind kind = Kind::kInstant;
  std::optional<ActionId> action;  // of a happening
  std::vector<ground::Literal> condition;  // positive and negative; an end's also its invariant's
  std::vector<AtomId> adds;
  std::vector<AtomId> deletes;
  std::vector<AtomId> conditional_adds;
  std::vector<AtomId> conditional_deletes;

  bool requires_true(AtomId a) const {
    return std::any_of(condition.begin(), condition.end(), [&](const ground::Literal& l) { return l.positive && l.atom == a; });
  }
  bool adds_atom(AtomId a) const { return std::find(adds.begin(), adds.end(), a) != adds.end(); }
  // Deleted and not added again (an add wins within one snap).
  bool deletes_atom(AtomId a) const { return !adds_atom(a) && std::find(deletes.begin(), deletes.end(), a) != deletes.end(); }
  bool starts(ActionId a) const { return kind == Kind::kStart && action == a; }
  bool ends(ActionId a) const { return kind == Kind::kEnd && action == a; }
};

std::vector<Snap> snaps_of(const ground::GroundTask& task) {
  std::vector<Snap> out;
  for (const ground::HappeningId id : task.happenings.ids()) {
    const Happening& h = task.happening(id);
    const ground::GroundAction& action = task.action(h.action);
    Snap s;
    s.name = std::string(h.kind == Kind::kStart ? "the start of " : h.kind == Kind::kEnd ? "the end of " : "") +
             ground::action_name(task, action);
    s.kind = h.kind;
    s.action = h.action;
    s.condition = h.condition.literals;
    if (h.kind == Kind::kEnd) {
      // The state before an end lies within the action's interval: its invariant holds there.
      s.condition.insert(s.condition.end(), action.invariant.literals.begin(), action.invariant.literals.end());
    }
    s.adds = h.effects.adds;
    s.deletes = h.effects.deletes;
    for (const ground::ConditionalEffect& e : h.conditional) {
      s.conditional_adds.insert(s.conditional_adds.end(), e.effects.adds.begin(), e.effects.adds.end());
      s.conditional_deletes.insert(s.conditional_deletes.end(), e.effects.deletes.begin(), e.effects.deletes.end());
    }
    out.push_back(std::move(s));
  }
  for (const ground::TimedInitialLiteral& til : task.timed_literals) {
    Snap s;
    s.name = "the timed literal " + std::string(til.literal.positive ? "" : "(not ") + ground::atom_name(task, task.atom(til.literal.atom)) +
             (til.literal.positive ? "" : ")") + " at " + til.time.to_decimal(3);
    (til.literal.positive ? s.adds : s.deletes).push_back(til.literal.atom);
    out.push_back(std::move(s));
  }
  return out;
}

class Checker {
 public:
  Checker(const ground::GroundTask& task, const Certificate& certificate)
      : task_(task), cert_(certificate), snaps_(snaps_of(task)), tracked_atom_(task.atoms.size(), kNone),
        tracked_action_(task.actions.size(), kNone), read_negatively_(task.atoms.size(), false),
        class_(task.atoms.size()), stand_in_of_(certificate.atoms.size(), kNone) {
    std::iota(class_.begin(), class_.end(), std::size_t{0});
    ground::for_each_condition(task, [&](const ground::Conjunction& c) {
      for (const ground::Literal& l : c.literals) {
        if (!l.positive) read_negatively_[l.atom] = true;
      }
    });
    initially_.assign(task.atoms.size(), false);
    for (const AtomId a : task.initial_atoms) initially_[a] = true;
  }

  CertificateVerdict run() {
    index_tracked();
    check_equalities();
    for (std::size_t g = 0; g < cert_.groups.size(); ++g) check_group(g);
    check_stand_ins();
    build_rules();
    for (const CertificateState& s : cert_.states) listed_.insert(key(s.atoms, s.running));
    check_initial_state();
    check_goal();
    check_closure();
    CertificateVerdict verdict;
    verdict.proves = true;
    verdict.atoms = cert_.atoms.size();
    verdict.actions = cert_.actions.size();
    verdict.groups = cert_.groups.size();
    verdict.states = listed_.size();
    verdict.reason = "the " + std::to_string(listed_.size()) + " states over " + std::to_string(cert_.atoms.size()) + " atoms and " +
                     std::to_string(cert_.actions.size()) + " running actions are closed under all " + std::to_string(snaps_.size()) +
                     " snap actions, include the initial state and miss the goal";
    return verdict;
  }

 private:
  // What a snap does to a tracked atom's abstract value.
  enum class Effect { kTrue, kFalse, kFalseOrKept };
  struct Rule {
    std::size_t snap = 0;
    std::vector<std::uint32_t> need_true;
    std::vector<std::uint32_t> need_false;
    std::vector<std::pair<std::uint32_t, Effect>> effects;
    std::uint32_t starts = kNone;  // tracked action
    std::uint32_t ends = kNone;
  };

  static std::string line(std::uint32_t number) { return "line " + std::to_string(number) + ": "; }
  std::string atom_text(AtomId a) const { return ground::atom_name(task_, task_.atom(a)); }
  std::string member_text(const GroupMember& m) const {
    return m.running ? "@" + ground::action_name(task_, task_.action(m.action)) : atom_text(m.atom);
  }

  void index_tracked() {
    for (std::size_t i = 0; i < cert_.atoms.size(); ++i) {
      if (tracked_atom_[cert_.atoms[i]] != kNone) throw NotProven{"the atom " + atom_text(cert_.atoms[i]) + " is tracked twice"};
      tracked_atom_[cert_.atoms[i]] = static_cast<std::uint32_t>(i);
    }
    for (std::size_t i = 0; i < cert_.actions.size(); ++i) {
      const ActionId a = cert_.actions[i];
      if (!task_.action(a).durative) throw NotProven{ground::action_name(task_, task_.action(a)) + " is not durative: nothing of it runs"};
      if (tracked_action_[a] != kNone) throw NotProven{ground::action_name(task_, task_.action(a)) + " is tracked twice"};
      tracked_action_[a] = static_cast<std::uint32_t>(i);
    }
  }

  // Equal atoms: true at the start alike, added and deleted by exactly the same snaps, never
  // conditionally.
  void check_equalities() {
    for (const auto& [a, b] : cert_.equal) {
      bool same = initially_[a] == initially_[b];
      for (const Snap& s : snaps_) {
        same = same && s.adds_atom(a) == s.adds_atom(b) && s.deletes_atom(a) == s.deletes_atom(b);
        const auto conditional = [&](AtomId x) {
          return std::count(s.conditional_adds.begin(), s.conditional_adds.end(), x) +
                 std::count(s.conditional_deletes.begin(), s.conditional_deletes.end(), x);
        };
        same = same && conditional(a) == 0 && conditional(b) == 0;
      }
      if (!same) throw NotProven{atom_text(a) + " and " + atom_text(b) + " are not always equal"};
      const std::size_t ra = find(a.index());
      const std::size_t rb = find(b.index());
      class_[ra] = rb;
    }
  }
  std::size_t find(std::size_t a) {
    while (class_[a] != a) a = class_[a] = class_[class_[a]];
    return a;
  }
  // `s` needs `a`, or an atom always equal to it, true.
  bool requires_class(const Snap& s, AtomId a) {
    return std::any_of(s.condition.begin(), s.condition.end(),
                       [&](const ground::Literal& l) { return l.positive && find(l.atom.index()) == find(a.index()); });
  }

  bool is_member(const std::vector<GroupMember>& members, AtomId a) const {
    return std::any_of(members.begin(), members.end(), [&](const GroupMember& m) { return !m.running && m.atom == a; });
  }
  bool is_member(const std::vector<GroupMember>& members, ActionId a) const {
    return std::any_of(members.begin(), members.end(), [&](const GroupMember& m) { return m.running && m.action == a; });
  }
  bool enters(const Snap& s, const GroupMember& m) const { return m.running ? s.starts(m.action) : s.adds_atom(m.atom); }
  bool leaves(const Snap& s, const GroupMember& m) const { return m.running ? s.ends(m.action) : s.deletes_atom(m.atom); }
  bool needs(const Snap& s, const GroupMember& m) { return m.running ? s.ends(m.action) : requires_class(s, m.atom); }

  // At most one member holds: at most one initially, and whatever makes one hold makes one
  // hold and needs another, which it takes away (the count stays at one).
  void check_group(std::size_t g) {
    const std::vector<GroupMember>& members = cert_.groups[g];
    const std::string where = line(cert_.group_lines[g]) + "group " + std::to_string(g) + " is not exclusive: ";
    const auto initially = std::count_if(members.begin(), members.end(), [&](const GroupMember& m) { return !m.running && initially_[m.atom]; });
    if (initially > 1) throw NotProven{where + "more than one member holds at the start"};
    for (const Snap& s : snaps_) {
      for (const GroupMember& m : members) {
        const bool conditional = !m.running && (std::count(s.conditional_adds.begin(), s.conditional_adds.end(), m.atom) != 0 ||
                                                std::count(s.conditional_deletes.begin(), s.conditional_deletes.end(), m.atom) != 0);
        if (conditional) throw NotProven{where + s.name + " changes " + member_text(m) + " conditionally"};
      }
      const auto entered = std::count_if(members.begin(), members.end(), [&](const GroupMember& m) { return enters(s, m); });
      if (entered == 0) continue;
      const bool swaps = std::any_of(members.begin(), members.end(), [&](const GroupMember& m) { return needs(s, m) && leaves(s, m); });
      if (entered > 1 || !swaps) {
        throw NotProven{where + s.name + (entered > 1 ? " makes two members hold" : " makes a member hold without needing and taking another")};
      }
    }
  }

  void check_stand_ins() {
    for (const CertificateStandIn& s : cert_.stand_ins) {
      const std::string where = line(s.line) + "the stand-in for " + atom_text(s.atom) + ": ";
      const std::uint32_t k = tracked_atom_[s.atom];
      if (k == kNone) throw NotProven{where + "the atom is not tracked"};
      if (stand_in_of_[k] != kNone) throw NotProven{where + "the atom has a stand-in already"};
      if (s.group >= cert_.groups.size()) throw NotProven{where + "there is no group " + std::to_string(s.group)};
      const std::vector<GroupMember>& group = cert_.groups[s.group];
      if (!is_member(group, s.atom)) throw NotProven{where + "the atom is not in group " + std::to_string(s.group)};
      for (const GroupMember& m : s.members) {
        const bool in = m.running ? is_member(group, m.action) : is_member(group, m.atom);
        if (!in || (!m.running && m.atom == s.atom)) throw NotProven{where + member_text(m) + " is not another member of its group"};
      }
      stand_in_of_[k] = static_cast<std::uint32_t>(&s - cert_.stand_ins.data());
    }
  }

  // Atoms whose abstract value may exceed the real one: never read negatively, no stand-in.
  bool relaxable(std::uint32_t k) const { return !read_negatively_[cert_.atoms[k]] && stand_in_of_[k] == kNone; }

  void build_rules() {
    for (std::size_t i = 0; i < snaps_.size(); ++i) {
      const Snap& s = snaps_[i];
      Rule rule;
      rule.snap = i;
      for (const ground::Literal& l : s.condition) {
        const std::uint32_t k = tracked_atom_[l.atom];
        if (k == kNone) continue;
        if (l.positive) {
          rule.need_true.push_back(k);
        } else if (stand_in_of_[k] == kNone) {
          rule.need_false.push_back(k);
        }
      }
      if (s.action && tracked_action_[*s.action] != kNone) {
        if (s.kind == Kind::kStart) rule.starts = tracked_action_[*s.action];
        if (s.kind == Kind::kEnd) rule.ends = tracked_action_[*s.action];
      }
      for (std::uint32_t k = 0; k < cert_.atoms.size(); ++k) {
        if (stand_in_of_[k] == kNone) {
          plain_effect(s, k, rule);
        } else {
          stand_in_effect(s, k, rule);
        }
      }
      // A snap that leaves every listed state as it is needs no look at each state.
      const bool identity = rule.starts == kNone && rule.ends == kNone &&
                            std::all_of(rule.effects.begin(), rule.effects.end(), [&](const std::pair<std::uint32_t, Effect>& e) {
                              return e.second == Effect::kFalseOrKept ||
                                     (e.second == Effect::kTrue &&
                                      std::find(rule.need_true.begin(), rule.need_true.end(), e.first) != rule.need_true.end());
                            });
      if (!identity) rules_.push_back(std::move(rule));
    }
  }

  void plain_effect(const Snap& s, std::uint32_t k, Rule& rule) {
    const AtomId a = cert_.atoms[k];
    const bool maybe_added = std::count(s.conditional_adds.begin(), s.conditional_adds.end(), a) != 0;
    const bool maybe_deleted = std::count(s.conditional_deletes.begin(), s.conditional_deletes.end(), a) != 0;
    if ((maybe_added || maybe_deleted) && !relaxable(k)) {
      throw NotProven{s.name + " changes the tracked atom " + atom_text(a) + " conditionally"};
    }
    if (s.adds_atom(a) || maybe_added) {
      rule.effects.emplace_back(k, Effect::kTrue);
    } else if (s.deletes_atom(a)) {
      rule.effects.emplace_back(k, relaxable(k) ? Effect::kFalseOrKept : Effect::kFalse);
    }
  }

  // The atom counts as true where it or a stand-in member holds; its group holds at most one.
  void stand_in_effect(const Snap& s, std::uint32_t k, Rule& rule) {
    const CertificateStandIn& stand_in = cert_.stand_ins[stand_in_of_[k]];
    std::vector<GroupMember> counted = stand_in.members;
    counted.push_back({false, cert_.atoms[k], {}});
    for (const GroupMember& m : counted) {
      const bool conditional = !m.running && (std::count(s.conditional_adds.begin(), s.conditional_adds.end(), m.atom) != 0 ||
                                              std::count(s.conditional_deletes.begin(), s.conditional_deletes.end(), m.atom) != 0);
      if (conditional) throw NotProven{s.name + " changes " + member_text(m) + " conditionally"};
    }
    // Needing a member that counts means the atom counts as true before.
    const bool needs_counted = std::any_of(counted.begin(), counted.end(), [&](const GroupMember& m) { return needs(s, m); });
    if (needs_counted && std::find(rule.need_true.begin(), rule.need_true.end(), k) == rule.need_true.end()) rule.need_true.push_back(k);
    if (std::any_of(counted.begin(), counted.end(), [&](const GroupMember& m) { return enters(s, m); })) {
      rule.effects.emplace_back(k, Effect::kTrue);
      return;
    }
    if (std::none_of(counted.begin(), counted.end(), [&](const GroupMember& m) { return leaves(s, m); })) return;
    // It takes a counted member away. If it needs a member of the group, that one held and no
    // other did; the atom is false after if that one was counted and is gone.
    const std::vector<GroupMember>& group = cert_.groups[stand_in.group];
    const auto needed = std::find_if(group.begin(), group.end(), [&](const GroupMember& m) { return needs(s, m); });
    if (needed == group.end()) {
      throw NotProven{s.name + " takes away what " + atom_text(cert_.atoms[k]) + " counts without needing a member of group " +
                      std::to_string(stand_in.group)};
    }
    const bool counted_and_gone = leaves(s, *needed) && std::any_of(counted.begin(), counted.end(), [&](const GroupMember& m) {
                                    return m.running == needed->running && (m.running ? m.action == needed->action : find(m.atom.index()) == find(needed->atom.index()));
                                  });
    if (counted_and_gone) rule.effects.emplace_back(k, Effect::kFalse);
  }

  static std::string key(const std::vector<bool>& atoms, const std::vector<std::pair<std::uint32_t, bool>>& running) {
    std::string out((atoms.size() + 7) / 8, '\0');
    for (std::size_t i = 0; i < atoms.size(); ++i) {
      if (atoms[i]) out[i / 8] = static_cast<char>(out[i / 8] | (1 << (i % 8)));
    }
    for (const auto& [action, many] : running) {
      const std::uint32_t word = action | (many ? 0x80000000U : 0U);
      char bytes[4];
      std::memcpy(bytes, &word, 4);
      out.append(bytes, 4);
    }
    return out;
  }

  void check_initial_state() {
    std::vector<bool> bits(cert_.atoms.size(), false);
    for (std::uint32_t k = 0; k < cert_.atoms.size(); ++k) {
      bits[k] = initially_[cert_.atoms[k]];
      if (stand_in_of_[k] == kNone) continue;
      for (const GroupMember& m : cert_.stand_ins[stand_in_of_[k]].members) bits[k] = bits[k] || (!m.running && initially_[m.atom]);
    }
    if (listed_.count(key(bits, {})) == 0) throw NotProven{"the initial state is not listed"};
  }

  // A listed state with no tracked action running may be a goal state if no disjunct's tracked
  // literals rule it out.
  void check_goal() {
    for (const CertificateState& s : cert_.states) {
      if (!s.running.empty()) continue;
      for (const ground::Conjunction& goal : task_.goal) {
        const bool ruled_out = std::any_of(goal.literals.begin(), goal.literals.end(), [&](const ground::Literal& l) {
          const std::uint32_t k = tracked_atom_[l.atom];
          if (k == kNone) return false;
          if (l.positive) return !s.atoms[k];
          return stand_in_of_[k] == kNone && s.atoms[k];
        });
        if (!ruled_out) throw NotProven{line(s.line) + "the state may satisfy the goal"};
      }
    }
  }

  bool invariants_hold(const std::vector<bool>& atoms, const std::vector<std::pair<std::uint32_t, bool>>& running) const {
    for (const auto& [r, many] : running) {
      for (const ground::Literal& l : task_.action(cert_.actions[r]).invariant.literals) {
        const std::uint32_t k = tracked_atom_[l.atom];
        if (k == kNone) continue;
        if (l.positive && !atoms[k]) return false;
        if (!l.positive && stand_in_of_[k] == kNone && atoms[k]) return false;
      }
    }
    return true;
  }

  // The successor, or one listed above it where the relaxable atoms it makes false are kept.
  void require_listed(const CertificateState& from, const Rule& rule, std::vector<bool> atoms,
                      const std::vector<std::pair<std::uint32_t, bool>>& running) {
    if (!invariants_hold(atoms, running)) return;  // no full state gets there
    if (listed_.count(key(atoms, running)) != 0) return;
    for (const auto& [k, effect] : rule.effects) {
      if (effect == Effect::kFalseOrKept) atoms[k] = from.atoms[k];
    }
    if (listed_.count(key(atoms, running)) != 0) return;
    throw NotProven{line(from.line) + "the state is not closed: " + snaps_[rule.snap].name + " leads to a state not listed"};
  }

  void check_closure() {
    for (const CertificateState& s : cert_.states) {
      for (const Rule& rule : rules_) {
        if (std::any_of(rule.need_true.begin(), rule.need_true.end(), [&](std::uint32_t k) { return !s.atoms[k]; })) continue;
        if (std::any_of(rule.need_false.begin(), rule.need_false.end(), [&](std::uint32_t k) { return s.atoms[k]; })) continue;
        std::vector<std::pair<std::uint32_t, bool>> running = s.running;
        const auto entry = [&](std::uint32_t action) {
          return std::find_if(running.begin(), running.end(), [&](const auto& r) { return r.first == action; });
        };
        if (rule.ends != kNone && entry(rule.ends) == running.end()) continue;
        std::vector<bool> atoms = s.atoms;
        for (const auto& [k, effect] : rule.effects) atoms[k] = effect == Effect::kTrue;
        if (rule.starts != kNone) {
          const auto it = entry(rule.starts);
          if (it != running.end()) {
            it->second = true;
          } else {
            running.insert(std::upper_bound(running.begin(), running.end(), std::pair{rule.starts, true},
                                            [](const auto& x, const auto& y) { return x.first < y.first; }),
                           {rule.starts, false});
          }
        }
        if (rule.ends != kNone) {
          const auto it = entry(rule.ends);
          if (it->second) {
            // More than once: once left, or more than once still.
            it->second = false;
            require_listed(s, rule, atoms, running);
            it->second = true;
          } else {
            running.erase(it);
          }
        }
        require_listed(s, rule, atoms, running);
      }
    }
  }

  const ground::GroundTask& task_;
  const Certificate& cert_;
  std::vector<Snap> snaps_;
  IdVector<AtomId, std::uint32_t> tracked_atom_;
  IdVector<ActionId, std::uint32_t> tracked_action_;
  IdVector<AtomId, bool> read_negatively_;
  IdVector<AtomId, bool> initially_;
  std::vector<std::size_t> class_;
  std::vector<std::uint32_t> stand_in_of_;  // by tracked atom: into the stand-ins
  std::vector<Rule> rules_;
  std::unordered_set<std::string> listed_;
};

}  // namespace

CertificateVerdict check_certificate(const ground::GroundTask& task, std::shared_ptr<const pddl::SourceFile> file) {
  const ReadCertificate read = read_certificate(task, *file);
  if (!read.certificate) return {false, read.mismatch, 0, 0, 0, 0};
  try {
    return Checker(task, *read.certificate).run();
  } catch (const NotProven& not_proven) {
    return {false, not_proven.reason, read.certificate->atoms.size(), read.certificate->actions.size(), read.certificate->groups.size(),
            read.certificate->states.size()};
  }
}

CertificateVerdict check_certificate_file(const ground::GroundTask& task, const std::string& path) {
  return check_certificate(task, pddl::SourceFile::load(path));
}

}  // namespace dartplan::validate
