# One library per pipeline stage, linked in the direction data flows.

add_library(dartplan_pddl
  pddl/definition.cpp
  pddl/domain.cpp
  pddl/domain_parser.cpp
  pddl/formula_parser.cpp
  pddl/forms.cpp
  pddl/lexer.cpp
  pddl/names.cpp
  pddl/problem_parser.cpp
  pddl/requirements.cpp
  pddl/sexpr.cpp
  pddl/source.cpp
)
target_link_libraries(dartplan_pddl PUBLIC dartplan_options)
add_library(dartplan::pddl ALIAS dartplan_pddl)

add_library(dartplan_io
  io/diagnostics.cpp
  io/pddl_printer.cpp
  io/task_summary.cpp
)
target_link_libraries(dartplan_io PUBLIC dartplan_pddl PRIVATE fmt::fmt)
add_library(dartplan::io ALIAS dartplan_io)

add_executable(dartplan
  cli/main.cpp
  cli/check_command.cpp
)
target_link_libraries(dartplan PRIVATE dartplan_io dartplan_pddl Boost::program_options)
# The executable sits at build/dartplan, where the README and scripts expect it.
set_target_properties(dartplan PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
