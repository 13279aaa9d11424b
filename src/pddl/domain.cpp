#include "dartplan/pddl/domain.hpp"

#include <algorithm>
#include <vector>

namespace dartplan::pddl {

bool Domain::is_subtype(TypeId sub, TypeId super) const {
  if (sub == super || super == kObjectType) return true;
  // Walk up the hierarchy; it is acyclic (the parser checks) and small.
  std::vector<TypeId> pending{sub};
  std::vector<bool> seen(types.size(), false);
  while (!pending.empty()) {
    const TypeId current = pending.back();
    pending.pop_back();
    for (const TypeId parent : types[current.index()].parents) {
      if (parent == super) return true;
      if (!seen[parent.index()]) {
        seen[parent.index()] = true;
        pending.push_back(parent);
      }
    }
  }
  return false;
}

bool Domain::has_subtype(const std::vector<TypeId>& some, const std::vector<TypeId>& super) const {
  return std::any_of(some.begin(), some.end(), [&](TypeId s) {
    return std::any_of(super.begin(), super.end(), [&](TypeId p) { return is_subtype(s, p); });
  });
}

bool Domain::types_overlap(const std::vector<TypeId>& a, const std::vector<TypeId>& b) const {
  auto below = [&](TypeId t, const std::vector<TypeId>& set) {
    return std::any_of(set.begin(), set.end(), [&](TypeId s) { return is_subtype(t, s); });
  };
  for (std::size_t t = 0; t < types.size(); ++t) {
    if (below(TypeId{t}, a) && below(TypeId{t}, b)) return true;
  }
  return false;
}

std::string Domain::type_name(const std::vector<TypeId>& set) const {
  if (set.size() == 1) return types[set.front().index()].name;
  std::string result = "(either";
  for (const TypeId t : set) result += " " + types[t.index()].name;
  return result + ")";
}

}  // namespace dartplan::pddl
