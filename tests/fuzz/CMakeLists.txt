# Built only with -DDARTPLAN_FUZZ=ON and clang (see tools/fuzz-parser.sh); not part of CTest.
add_executable(parser_fuzz parser_fuzz.cpp)
target_link_libraries(parser_fuzz PRIVATE dartplan_io dartplan_pddl dartplan_options)
target_link_options(parser_fuzz PRIVATE -fsanitize=fuzzer)
