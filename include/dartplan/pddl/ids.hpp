#pragma once

#include <compare>
#include <cstddef>
#include <cstdint>
#include <functional>

namespace dartplan {

// A dense index into one table, typed so that ids of different tables cannot be mixed up.
template <class Tag>
struct StrongId {
  std::uint32_t value = 0;

  constexpr StrongId() = default;
  constexpr explicit StrongId(std::uint32_t v) : value(v) {}
  constexpr explicit StrongId(std::size_t v) : value(static_cast<std::uint32_t>(v)) {}
  constexpr std::size_t index() const { return value; }
  constexpr auto operator<=>(const StrongId&) const = default;
};

}  // namespace dartplan

template <class Tag>
struct std::hash<dartplan::StrongId<Tag>> {
  std::size_t operator()(const dartplan::StrongId<Tag>& id) const noexcept {
    return std::hash<std::uint32_t>{}(id.value);
  }
};

namespace dartplan::pddl {

using TypeId = StrongId<struct TypeTag>;
using ObjectId = StrongId<struct ObjectTag>;
using PredicateId = StrongId<struct PredicateTag>;
using FunctionId = StrongId<struct FunctionTag>;
using VariableId = StrongId<struct VariableTag>;  // index into one action's variable table

// The root type every other type descends from.
inline constexpr TypeId kObjectType{std::uint32_t{0}};

}  // namespace dartplan::pddl
