#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "dartplan/pddl/term.hpp"

namespace dartplan::ground {

// The objects `terms` denote when each variable has the object `binding[variable]` (object
// terms stand for themselves; an empty binding suits terms without variables).
inline std::vector<std::uint32_t> bind_terms(const std::vector<pddl::Term>& terms, std::span<const std::uint32_t> binding) {
  std::vector<std::uint32_t> args;
  args.reserve(terms.size());
  for (const pddl::Term& t : terms) args.push_back(t.is_variable() ? binding[t.id] : t.id);
  return args;
}

}  // namespace dartplan::ground
