cmake_minimum_required(VERSION 3.25)
project(dartplan VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DARTPLAN_BUILD_TESTS "Build the GoogleTest suites" ON)
option(DARTPLAN_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(DARTPLAN_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

# System packages only; nothing is downloaded at configure time.
find_package(PkgConfig REQUIRED)
pkg_check_modules(Z3 REQUIRED IMPORTED_TARGET z3)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)  # and the header-only libraries
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

include(cmake/Options.cmake)

configure_file(include/dartplan/version.hpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/dartplan/version.hpp @ONLY)

add_subdirectory(src)
add_subdirectory(tools/parse_bench)

if(DARTPLAN_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(DARTPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
