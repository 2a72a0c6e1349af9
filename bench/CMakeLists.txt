# Every bench/<name>_bench.cpp is one Google Benchmark program: build/bin/bench_<name>.
file(GLOB COTTL_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src IN LISTS COTTL_BENCH_SOURCES)
  get_filename_component(stem ${src} NAME_WE)
  string(REGEX REPLACE "_bench$" "" stem ${stem})
  cottl_bench(bench_${stem} SOURCES ${src})
endforeach()
