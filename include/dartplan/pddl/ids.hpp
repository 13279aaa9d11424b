#pragma once

#include "dartplan/core/strong_id.hpp"

namespace dartplan::pddl {

using TypeId = StrongId<struct TypeTag>;
using ObjectId = StrongId<struct ObjectTag>;
using PredicateId = StrongId<struct PredicateTag>;
using FunctionId = StrongId<struct FunctionTag>;
using VariableId = StrongId<struct VariableTag>;  // index into one action's variable table

// The root type every other type descends from.
inline constexpr TypeId kObjectType{std::uint32_t{0}};

}  // namespace dartplan::pddl
