#pragma once

#include <z3++.h>

#include <string>

namespace dartplan::solve {

// Sets NAME to VALUE's text read as a Boolean ("true", "false"), an unsigned integer, a
// decimal, or else a symbol.
void set_z3_parameter(z3::params& params, const std::string& name, const std::string& value);

}  // namespace dartplan::solve
