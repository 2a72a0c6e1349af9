# libFuzzer targets, built with clang (the main build may use g++): the ltl and base sources
# are compiled again with -fsanitize=fuzzer,address,undefined into one self-contained binary.
# ctest runs it for a bounded time on the committed seed corpus (label: fuzz).
find_program(COTTL_CLANGXX NAMES clang++-14 clang++)
if(NOT COTTL_CLANGXX)
  message(STATUS "fuzz: clang++ not found, fuzz targets skipped")
  return()
endif()

set(COTTL_FUZZ_TIME 20 CACHE STRING "Seconds each fuzz test runs under ctest")
set(fuzz_sources
  ${CMAKE_SOURCE_DIR}/src/base/assert.cpp
  ${CMAKE_SOURCE_DIR}/src/base/error.cpp
  ${CMAKE_SOURCE_DIR}/src/base/text.cpp
  ${CMAKE_SOURCE_DIR}/src/ltl/formula.cpp
  ${CMAKE_SOURCE_DIR}/src/ltl/parse.cpp
  ${CMAKE_SOURCE_DIR}/src/ltl/parse_infix.cpp
  ${CMAKE_SOURCE_DIR}/src/ltl/parse_prefix.cpp
  ${CMAKE_SOURCE_DIR}/src/ltl/print.cpp)
file(GLOB fuzz_headers ${CMAKE_SOURCE_DIR}/include/cottl/base/*.hpp
  ${CMAKE_SOURCE_DIR}/include/cottl/ltl/*.hpp ${CMAKE_SOURCE_DIR}/src/ltl/*.hpp)

set(fuzz_bin ${CMAKE_BINARY_DIR}/bin/fuzz_ltl_parse)
add_custom_command(OUTPUT ${fuzz_bin}
  COMMAND ${COTTL_CLANGXX} -std=c++20 -O1 -g -fno-omit-frame-pointer
          -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
          -I${CMAKE_SOURCE_DIR}/include -I${CMAKE_SOURCE_DIR}/src
          ${fuzz_sources} ${CMAKE_CURRENT_SOURCE_DIR}/ltl_parse_fuzz.cpp -o ${fuzz_bin}
  DEPENDS ${fuzz_sources} ${fuzz_headers} ${CMAKE_CURRENT_SOURCE_DIR}/ltl_parse_fuzz.cpp
  COMMENT "Building the libFuzzer target fuzz_ltl_parse with ${COTTL_CLANGXX}"
  VERBATIM)
add_custom_target(fuzz_ltl_parse ALL DEPENDS ${fuzz_bin})

if(COTTL_BUILD_TESTS)
  # New inputs go to a scratch folder in the build tree; the committed corpus is only read.
  set(work ${CMAKE_BINARY_DIR}/fuzz/ltl_parse_work)
  add_test(NAME fuzz_ltl_parse
    COMMAND sh -c "mkdir -p '${work}' && exec '${fuzz_bin}' -max_total_time=${COTTL_FUZZ_TIME} -timeout=10 -rss_limit_mb=2048 -max_len=4096 -print_final_stats=1 '${work}' '${CMAKE_CURRENT_SOURCE_DIR}/corpus/ltl_parse'")
  set_tests_properties(fuzz_ltl_parse PROPERTIES LABELS fuzz TIMEOUT 90)
endif()
