#pragma once

#include <string>

#include "dartplan/pddl/errors.hpp"

namespace dartplan::io {

// `file:line:col: error: message`, then the offending line and a caret under the column.
std::string format_diagnostic(const pddl::InputError& error);

// The same for a warning about a position in a source file.
std::string format_warning(const pddl::SourceLoc& loc, const std::string& message);

}  // namespace dartplan::io
