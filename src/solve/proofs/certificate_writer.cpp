#include "certificate_writer.hpp"

#include <algorithm>

namespace dartplan::solve::proofs {

namespace {

constexpr const char* kHeader = "dartplan-unsolvability-certificate 1\n";

std::string comment(const std::string& text) {
  std::string out = "; ";
  for (const char c : text) out += c == '\n' ? std::string("\n; ") : std::string(1, c);
  return out + "\n";
}

std::string action_reference(const ground::GroundTask& task, ground::ActionId id) {
  const ground::GroundAction& action = task.action(id);
  std::string text = "@" + ground::action_name(task, action);
  if (action.variant != 0) text += "#" + std::to_string(action.variant);
  return text;
}

std::string atom_reference(const ground::GroundTask& task, ground::AtomId id) { return ground::atom_name(task, task.atom(id)); }

// Four atoms a hex digit, the first atom the lowest bit of the first digit.
std::string hex_bits(const std::vector<bool>& bits) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string text(std::max<std::size_t>(1, (bits.size() + 3) / 4), '0');
  for (std::size_t i = 0; i < bits.size(); ++i) {
    if (!bits[i]) continue;
    const auto digit = static_cast<std::size_t>(text[i / 4] >= 'a' ? text[i / 4] - 'a' + 10 : text[i / 4] - '0');
    text[i / 4] = kDigits[digit | (std::size_t{1} << (i % 4))];
  }
  return text;
}

}  // namespace

std::string write_certificate(const ground::GroundTask& task, const ProjectedTask& projection,
                              const std::vector<SnapState>& reached, const std::string& explanation) {
  std::string out = kHeader;
  out += comment(explanation);
  out += comment(
      "Every state a plan passes through, abstracted to the atoms and actions below, is one of the states listed.\n"
      "An atom with a stand-in counts as true where a member of its group named there holds.");
  // Atoms nobody kept deletes are true throughout: the checker need not track them.
  std::vector<bool> untracked(projection.atoms.size(), false);
  for (const std::uint32_t a : projection.never_deleted) untracked[a] = true;
  std::vector<std::uint32_t> tracked;
  for (std::uint32_t a = 0; a < projection.atoms.size(); ++a) {
    if (untracked[a]) continue;
    tracked.push_back(a);
    out += "atom " + atom_reference(task, projection.atoms[a]) + "\n";
  }
  for (const ground::ActionId id : projection.durative) out += "action " + action_reference(task, id) + "\n";
  for (const ExclusiveGroup& group : projection.groups) {
    out += "group";
    for (const ground::AtomId a : group.atoms) out += " " + atom_reference(task, a);
    for (const ground::ActionId r : group.running) out += " " + action_reference(task, r);
    out += "\n";
  }
  for (const StandIn& s : projection.stand_ins) {
    out += "stand-in " + atom_reference(task, projection.atoms[s.atom]) + " " + std::to_string(s.group);
    for (const ground::AtomId a : s.atoms) out += " " + atom_reference(task, a);
    for (const ground::ActionId r : s.running) out += " " + action_reference(task, r);
    out += "\n";
  }
  for (const auto& [a, b] : projection.always_equal) out += "equal " + atom_reference(task, a) + " " + atom_reference(task, b) + "\n";
  for (const SnapState& state : reached) {
    std::vector<bool> bits(tracked.size());
    for (std::size_t i = 0; i < tracked.size(); ++i) bits[i] = state.has(tracked[i]);
    out += "state " + hex_bits(bits);
    for (const std::uint32_t r : state.running) {
      out += " " + std::to_string(r & ~SnapState::kManyTimes) + ((r & SnapState::kManyTimes) != 0 ? "*" : "");
    }
    out += "\n";
  }
  return out;
}

std::string write_relaxation_certificate(const std::string& explanation) {
  return std::string(kHeader) + comment(explanation) +
         comment("Ignoring deletes the goal is unreachable: the ground task has no goal left; nothing is tracked.") + "state 0\n";
}

}  // namespace dartplan::solve::proofs
