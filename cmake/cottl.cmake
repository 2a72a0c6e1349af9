# Helpers shared by the module, test and benchmark CMakeLists.

# cottl_module(NAME SOURCES a.cpp ... DEPS cottl_base ... [PRIVATE_DEPS ...])
# defines the static library cottl_<NAME> with the public headers in include/.
function(cottl_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(cottl_${name} STATIC ${M_SOURCES})
  target_include_directories(cottl_${name}
    PUBLIC ${CMAKE_SOURCE_DIR}/include
    PRIVATE ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(cottl_${name} PUBLIC ${M_DEPS} PRIVATE ${M_PRIVATE_DEPS})
  target_compile_definitions(cottl_${name} PRIVATE
    COTTL_DATA_DIR="${COTTL_DATA_DIR}")
endfunction()

# cottl_test(NAME SOURCES a_test.cpp ... DEPS cottl_ltl ... [LABELS fast|slow|data])
# defines a GoogleTest executable registered with ctest (one ctest entry per executable,
# so that ctest -j spreads executables across cores without per-test process start-up).
function(cottl_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(${name} PRIVATE ${T_DEPS} GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    COTTL_DATASETS_DIR="${COTTL_DATASETS_DIR}"
    COTTL_DATA_DIR="${COTTL_DATA_DIR}"
    COTTL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    COTTL_BINARY_DIR="${CMAKE_BINARY_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  add_test(NAME ${name} COMMAND ${name} --gtest_brief=1)
  if(NOT T_LABELS)
    set(T_LABELS fast)
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT})
endfunction()

# cottl_bench(NAME SOURCES a_bench.cpp ...): a Google Benchmark program in build/bin.
function(cottl_bench name)
  cmake_parse_arguments(B "" "" "SOURCES" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE cottl_all benchmark::benchmark)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/src)
  target_compile_definitions(${name} PRIVATE
    COTTL_DATASETS_DIR="${COTTL_DATASETS_DIR}" COTTL_DATA_DIR="${COTTL_DATA_DIR}")
endfunction()
