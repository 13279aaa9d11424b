# One library per pipeline stage, linked in the direction data flows.

add_library(dartplan_core
  core/rational.cpp
  core/resource_usage.cpp
  core/thread_priority.cpp
  core/time_units.cpp
)
target_link_libraries(dartplan_core PUBLIC dartplan_options Boost::headers)
add_library(dartplan::core ALIAS dartplan_core)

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
target_link_libraries(dartplan_pddl PUBLIC dartplan_core dartplan_options)
add_library(dartplan::pddl ALIAS dartplan_pddl)

add_library(dartplan_ground
  ground/decomposition.cpp
  ground/expression_grounder.cpp
  ground/ground_task.cpp
  ground/grounder.cpp
  ground/instantiator.cpp
  ground/fluent_values.cpp
  ground/interference.cpp
  ground/join_plan.cpp
  ground/normalizer.cpp
  ground/object_symmetry.cpp
  ground/reachability.cpp
  ground/relation_index.cpp
  ground/static_info.cpp
  ground/task_features.cpp
  ground/simplifier.cpp
  ground/task_builder.cpp
  ground/task_assembly.cpp
  ground/tuple_table.cpp
  ground/unary_resources.cpp
  ground/unit_durations.cpp
)
target_link_libraries(dartplan_ground PUBLIC dartplan_pddl dartplan_core dartplan_options)
add_library(dartplan::ground ALIAS dartplan_ground)

# The SMT encodings, one folder each under encodings/, registered by their own CMakeLists.txt.
add_subdirectory(${PROJECT_SOURCE_DIR}/encodings ${PROJECT_BINARY_DIR}/encodings)

add_library(dartplan_io
  io/diagnostics.cpp
  io/ground_printer.cpp
  io/logger.cpp
  io/pddl_printer.cpp
  io/task_summary.cpp
)
target_link_libraries(dartplan_io PUBLIC dartplan_pddl dartplan_ground PRIVATE fmt::fmt)
add_library(dartplan::io ALIAS dartplan_io)

# The validator shares only the parser with the rest of the pipeline, so it can judge any encoding.
add_library(dartplan_validate
  validate/evaluator.cpp
  validate/plan_parser.cpp
  validate/validator.cpp
)
target_link_libraries(dartplan_validate PUBLIC dartplan_pddl)
add_library(dartplan::validate ALIAS dartplan_validate)

# The unsolvability certificate checker shares the parser and the grounder, none of the prover.
add_library(dartplan_certificate_check
  validate/certificate_checker.cpp
  validate/certificate_reader.cpp
)
target_link_libraries(dartplan_certificate_check PUBLIC dartplan_ground)
add_library(dartplan::certificate_check ALIAS dartplan_certificate_check)

# The solve loop; it validates every plan it finds, so it links the validator.
add_library(dartplan_solve
  solve/bounds/bound_prover.cpp
  solve/bounds/job_shop_bound.cpp
  solve/bounds/lower_bound.cpp
  solve/bounds/object_positions.cpp
  solve/bounds/pair_lower_bound.cpp
  solve/bounds/resource_lower_bound.cpp
  solve/bounds/time_to_end.cpp
  solve/proofs/certificate_writer.cpp
  solve/proofs/repair_search.cpp
  solve/proofs/snap_projection.cpp
  solve/proofs/snap_reachability.cpp
  solve/proofs/unsolvability_prover.cpp
  solve/decomposed_planner.cpp
  solve/feature_table.cpp
  solve/improve/large_neighbourhood_search.cpp
  solve/improve/neighbourhoods.cpp
  solve/incumbent.cpp
  solve/plan_validation.cpp
  solve/planner.cpp
  solve/search/earliest_schedule.cpp
  solve/search/goal_groups.cpp
  solve/search/group_estimates.cpp
  solve/search/group_focus.cpp
  solve/search/greedy_search.cpp
  solve/search/interleaved_planner.cpp
  solve/search/macro_task.cpp
  solve/search/need_counts.cpp
  solve/search/relaxed_duration.cpp
  solve/search/relaxed_heuristic.cpp
  solve/search/sequential_search.cpp
  solve/search/timed_group_search.cpp
  solve/search/timeline.cpp
  solve/search_seed.cpp
  solve/smt/horizon_loop.cpp
  solve/smt/makespan_bisection.cpp
  solve/smt/plan_extraction.cpp
  solve/smt/solver_session.cpp
  solve/smt/whole_task_probe.cpp
  solve/smt/z3_parameters.cpp
  solve/solve_result.cpp
  solve/timed_plan.cpp
)
find_package(Threads REQUIRED)
target_link_libraries(dartplan_solve PUBLIC dartplan_encodings dartplan_validate dartplan_ground PRIVATE Threads::Threads)
add_library(dartplan::solve ALIAS dartplan_solve)

# Railway: the benchmark generator (networks, rolling stock, disruptions, written as PDDL) and
# the paper's plan metrics.
add_library(dartplan_railway
  railway/analysis.cpp
  railway/disruptions.cpp
  railway/explanation.cpp
  railway/gantt.cpp
  railway/generator.cpp
  railway/network.cpp
  railway/pddl_writer.cpp
)
target_link_libraries(dartplan_railway PUBLIC dartplan_options dartplan_validate PRIVATE fmt::fmt)
add_library(dartplan::railway ALIAS dartplan_railway)

add_executable(dartplan
  cli/main.cpp
  cli/analyze_command.cpp
  cli/arguments.cpp
  cli/check_command.cpp
  cli/check_proof_command.cpp
  cli/features_command.cpp
  cli/gantt_command.cpp
  cli/generate_command.cpp
  cli/ground_command.cpp
  cli/plan_output.cpp
  cli/progress_log.cpp
  cli/signal_guard.cpp
  cli/solve_command.cpp
  cli/validate_command.cpp
  cli/watched_solve.cpp
)
target_link_libraries(dartplan PRIVATE Threads::Threads dartplan_solve dartplan_railway dartplan_io dartplan_ground dartplan_validate dartplan_certificate_check dartplan_pddl
  Boost::program_options fmt::fmt nlohmann_json::nlohmann_json)
# The executable sits at build/dartplan, where the README and scripts expect it.
set_target_properties(dartplan PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
