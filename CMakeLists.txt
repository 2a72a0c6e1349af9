cmake_minimum_required(VERSION 3.25)
project(cottl VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(COTTL_BUILD_TESTS "Build the unit tests" ON)
option(COTTL_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(COTTL_BUILD_FUZZ "Build the libFuzzer targets (needs clang)" ON)
option(COTTL_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(COTTL_WERROR "Treat warnings as errors" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
if(COTTL_WERROR)
  add_compile_options(-Werror)
endif()
if(COTTL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Threads REQUIRED)
find_package(tl-expected REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(CURL REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

# Where the tool finds its shipped data and where tests find the evaluation data.
set(COTTL_DATA_DIR "${CMAKE_SOURCE_DIR}/data" CACHE PATH "Shipped domains, prompts and maps")
set(COTTL_DATASETS_DIR "${CMAKE_SOURCE_DIR}/../shared/datasets" CACHE PATH "Evaluation datasets")

include(cmake/cottl.cmake)

# Modules, lowest first; each has src/<module>/CMakeLists.txt defining cottl_<module>.
set(COTTL_MODULES base ltl automata nlp rules llm pipeline eval planner)
set(COTTL_PRESENT_MODULES "")
foreach(m IN LISTS COTTL_MODULES)
  if(EXISTS ${CMAKE_SOURCE_DIR}/src/${m}/CMakeLists.txt)
    add_subdirectory(src/${m})
    list(APPEND COTTL_PRESENT_MODULES ${m})
  endif()
endforeach()

# One target that carries every module, for the executable, benchmarks and fuzzers.
add_library(cottl_all INTERFACE)
foreach(m IN LISTS COTTL_PRESENT_MODULES)
  target_link_libraries(cottl_all INTERFACE cottl_${m})
endforeach()

add_subdirectory(tools/cottl)

if(COTTL_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(COTTL_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(COTTL_BUILD_FUZZ AND EXISTS ${CMAKE_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
