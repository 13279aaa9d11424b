#include "dartplan/solve/z3_parameters.hpp"

#include <z3++.h>

#include <limits>

#include "z3_parameter_setting.hpp"

namespace dartplan::solve {

void set_z3_parameter(z3::params& params, const std::string& name, const std::string& value) {
  // The text's form decides the type: Z3 refuses a parameter set with another type than its own
  // (an unsigned given as a symbol), and reports that when the parameters reach a solver.
  if (value == "true" || value == "false") {
    params.set(name.c_str(), value == "true");
    return;
  }
  const bool digits = !value.empty() && value.find_first_not_of("0123456789") == std::string::npos;
  if (digits && value.size() <= 10 && std::stoull(value) <= std::numeric_limits<unsigned>::max()) {
    params.set(name.c_str(), static_cast<unsigned>(std::stoull(value)));
    return;
  }
  if (!value.empty() && value.find_first_not_of("0123456789.") == std::string::npos &&
      value.find('.') == value.rfind('.') && value != ".") {
    params.set(name.c_str(), std::stod(value));
    return;
  }
  params.set(name.c_str(), value.c_str());
}

std::string z3_parameter_problem(const std::string& name, const std::string& value) {
  try {
    z3::context context;
    z3::solver solver(context, z3::solver::simple());
    z3::params params(context);
    set_z3_parameter(params, name, value);
    solver.set(params);
    // Z3 checks the names and types only when a check starts.
    solver.add(context.bool_val(true));
    if (solver.check() == z3::unknown) return solver.reason_unknown();
  } catch (const z3::exception& error) {
    // Z3 follows an unknown name with its list of every parameter: the first line says it.
    const std::string message = error.msg();
    return message.substr(0, message.find('\n'));
  }
  return {};
}

}  // namespace dartplan::solve
