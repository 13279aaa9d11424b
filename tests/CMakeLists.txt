find_package(GTest REQUIRED)
include(GoogleTest)

# Paths the tests read: the project's own files, and ../shared when it is there.
add_library(dartplan_test_support INTERFACE)
target_include_directories(dartplan_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(dartplan_test_support INTERFACE
  DARTPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DARTPLAN_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
target_link_libraries(dartplan_test_support INTERFACE dartplan_io dartplan_pddl GTest::gtest GTest::gtest_main)

add_executable(core_tests core/rational_test.cpp)
target_link_libraries(core_tests PRIVATE dartplan_test_support)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)

add_executable(pddl_tests
  pddl/benchmark_files_test.cpp
  pddl/domain_parser_test.cpp
  pddl/lexer_test.cpp
  pddl/malformed_input_test.cpp
  pddl/problem_parser_test.cpp
  pddl/sexpr_test.cpp
)
target_link_libraries(pddl_tests PRIVATE dartplan_test_support dartplan_options)
gtest_discover_tests(pddl_tests DISCOVERY_TIMEOUT 60)

add_executable(validate_tests
  validate/invalid_plans_test.cpp
  validate/mutation_test.cpp
  validate/published_plans_test.cpp
)
target_link_libraries(validate_tests PRIVATE dartplan_test_support dartplan_validate dartplan_options)
gtest_discover_tests(validate_tests DISCOVERY_TIMEOUT 60)

add_executable(ground_tests
  ground/benchmark_grounding_test.cpp
  ground/grounder_test.cpp
  ground/normalizer_test.cpp
  ground/reference_comparison_test.cpp
  ground/reference_grounder.cpp
  ground/tuple_table_test.cpp
)
target_link_libraries(ground_tests PRIVATE dartplan_test_support dartplan_ground dartplan_options)
target_include_directories(ground_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)  # the grounder's own tuple table
gtest_discover_tests(ground_tests DISCOVERY_TIMEOUT 60)

add_executable(cli_tests cli/cli_test.cpp)
target_link_libraries(cli_tests PRIVATE dartplan_test_support dartplan_options)
target_compile_definitions(cli_tests PRIVATE DARTPLAN_BINARY="$<TARGET_FILE:dartplan>")
add_dependencies(cli_tests dartplan)
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60)

# Benchmarks: only with `ctest -L bench`, never in the default run (tools/test.sh excludes them).
add_test(NAME bench.parse COMMAND ${PROJECT_SOURCE_DIR}/tools/bench-parse.sh ${PROJECT_BINARY_DIR}/bench-results/parse.csv)
set_tests_properties(bench.parse PROPERTIES LABELS bench)
add_test(NAME bench.ground COMMAND ${PROJECT_SOURCE_DIR}/tools/bench-ground.sh ${PROJECT_BINARY_DIR}/bench-results/ground.csv)
set_tests_properties(bench.ground PROPERTIES LABELS bench)

add_executable(encoding_tests encodings/conformance_test.cpp encodings/feature_table_test.cpp
  encodings/timed_literals_test.cpp)
target_link_libraries(encoding_tests PRIVATE dartplan_test_support dartplan_solve dartplan_railway dartplan_options)
gtest_discover_tests(encoding_tests DISCOVERY_TIMEOUT 60)

add_executable(solve_tests solve/planner_test.cpp solve/lower_bound_test.cpp solve/sequential_search_test.cpp
  solve/interleaved_search_test.cpp solve/neighbourhoods_test.cpp solve/projection_proof_test.cpp solve/relaxed_heuristics_test.cpp
  solve/symmetry_test.cpp solve/thread_priority_test.cpp)
target_link_libraries(solve_tests PRIVATE dartplan_test_support dartplan_solve dartplan_railway dartplan_options)
# The search's internal pieces (src/solve/search) are tested where a plan cannot show their bugs.
target_include_directories(solve_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
gtest_discover_tests(solve_tests DISCOVERY_TIMEOUT 60)
add_test(NAME bench.solve COMMAND ${PROJECT_SOURCE_DIR}/tools/bench-solve.sh ${PROJECT_BINARY_DIR}/bench-results/solve.csv)
set_tests_properties(bench.solve PROPERTIES LABELS bench)

add_executable(proof_tests proofs/certificate_checker_test.cpp)
target_link_libraries(proof_tests PRIVATE dartplan_test_support dartplan_solve dartplan_railway dartplan_certificate_check dartplan_options)
gtest_discover_tests(proof_tests DISCOVERY_TIMEOUT 60)

add_executable(railway_tests railway/railway_domain_test.cpp railway/generator_test.cpp railway/analysis_test.cpp
  railway/gantt_test.cpp)
target_link_libraries(railway_tests PRIVATE dartplan_test_support dartplan_solve dartplan_railway dartplan_options)
gtest_discover_tests(railway_tests DISCOVERY_TIMEOUT 60)

# The benchmark runner and report scripts (tools/bench, tools/report) on a tiny generated suite.
add_test(NAME tools.bench_and_report COMMAND ${PROJECT_SOURCE_DIR}/tests/tools/bench_report_test.sh $<TARGET_FILE:dartplan>)
add_test(NAME tools.bench_ipc COMMAND ${PROJECT_SOURCE_DIR}/tests/tools/bench_ipc_test.sh $<TARGET_FILE:dartplan>)

# The command line under faults and bad input (signals, memory limits, garbled plans, options out
# of range, edge numbers), through the binary CMake built.
add_test(NAME faults.command_line COMMAND ${PROJECT_SOURCE_DIR}/tests/faults/faults_test.sh $<TARGET_FILE:dartplan>)
set_tests_properties(faults.command_line PROPERTIES LABELS faults TIMEOUT 300)
