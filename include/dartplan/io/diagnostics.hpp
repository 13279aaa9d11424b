#pragma once

#include <string>

#include "dartplan/pddl/errors.hpp"

namespace dartplan::io {

// `file:line:col: error: message`, then the offending line and a caret under the column.
std::string format_diagnostic(const pddl::InputError& error);

}  // namespace dartplan::io
