#pragma once

// The state the validator steps through: ground atoms that hold and values of ground fluents.

#include <cstdint>
#include <functional>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "dartplan/core/rational.hpp"

namespace dartplan::validate {

// A ground atom or fluent: its predicate or function id, then its object ids.
struct GroundKey {
  std::vector<std::uint32_t> ids;
  bool operator==(const GroundKey&) const = default;
};

struct GroundKeyHash {
  std::size_t operator()(const GroundKey& key) const noexcept {
    std::size_t h = key.ids.size();
    for (const std::uint32_t id : key.ids) h = h * 1000003U ^ std::hash<std::uint32_t>{}(id);
    return h;
  }
};

struct WorldState {
  std::unordered_set<GroundKey, GroundKeyHash> atoms;
  std::unordered_map<GroundKey, Rational, GroundKeyHash> values;
};

}  // namespace dartplan::validate
