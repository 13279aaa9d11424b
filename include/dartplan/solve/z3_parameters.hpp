#pragma once

// `--z3-param NAME=VALUE`: Z3 takes a parameter's value typed (a number, a Boolean, a symbol),
// so the text is read by its form (true/false, an unsigned, a decimal, else a symbol) and Z3
// checks that against the type it declares; a name Z3 does not know, or a value of the wrong
// type, is the user's error, found before any solving starts.

#include <string>

namespace dartplan::solve {

// Empty when Z3's solver takes NAME=VALUE; otherwise what is wrong with it, in Z3's words.
std::string z3_parameter_problem(const std::string& name, const std::string& value);

}  // namespace dartplan::solve
