#pragma once

// Reads an unsolvability certificate (the format: dartplan/validate/certificate_checker.hpp)
// and resolves its names against a ground task.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dartplan/ground/ground_task.hpp"
#include "dartplan/pddl/source.hpp"

namespace dartplan::validate {

// An atom, or an action running.
struct GroupMember {
  bool running = false;
  ground::AtomId atom;
  ground::ActionId action;
};

struct CertificateStandIn {
  ground::AtomId atom;
  std::size_t group = 0;
  std::vector<GroupMember> members;
  std::uint32_t line = 0;
};

struct CertificateState {
  std::vector<bool> atoms;                               // by tracked atom
  std::vector<std::pair<std::uint32_t, bool>> running;   // tracked action, more than once
  std::uint32_t line = 0;
};

struct Certificate {
  std::vector<ground::AtomId> atoms;
  std::vector<ground::ActionId> actions;
  std::vector<std::vector<GroupMember>> groups;
  std::vector<std::uint32_t> group_lines;
  std::vector<CertificateStandIn> stand_ins;
  std::vector<std::pair<ground::AtomId, ground::AtomId>> equal;
  std::vector<CertificateState> states;
};

// Either the certificate, or why it does not fit this task ("line 12: (free p9) is not an
// atom this task can change"). Malformed text throws pddl::SyntaxError.
struct ReadCertificate {
  std::optional<Certificate> certificate;
  std::string mismatch;
};

ReadCertificate read_certificate(const ground::GroundTask& task, const pddl::SourceFile& file);

}  // namespace dartplan::validate
