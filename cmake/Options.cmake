# Warning and sanitizer flags as INTERFACE targets, linked by every dartplan target.

add_library(dartplan_warnings INTERFACE)
target_compile_options(dartplan_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion
    -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast>
  # GCC 12 reports std::string concatenation as overlapping memcpy (a known false positive).
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)

add_library(dartplan_sanitizers INTERFACE)
if(DARTPLAN_SANITIZE)
  target_compile_options(dartplan_sanitizers INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(dartplan_sanitizers INTERFACE -fsanitize=address,undefined)
endif()
if(DARTPLAN_FUZZ)
  # Instrument every library for coverage; the fuzz executables add the libFuzzer main.
  target_compile_options(dartplan_sanitizers INTERFACE
    -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  target_link_options(dartplan_sanitizers INTERFACE -fsanitize=address,undefined)
endif()

add_library(dartplan_options INTERFACE)
target_link_libraries(dartplan_options INTERFACE dartplan_warnings dartplan_sanitizers)
target_include_directories(dartplan_options INTERFACE
  ${PROJECT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/generated)
