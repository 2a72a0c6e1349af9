# Every <name>_test.cpp here is its own test executable automata_<name>_test.
file(GLOB COTTL_AUTOMATA_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src IN LISTS COTTL_AUTOMATA_TESTS)
  get_filename_component(stem ${src} NAME_WE)
  if(stem STREQUAL "cli_test")
    # Runs the built binary.
    cottl_test(automata_${stem} SOURCES ${src} DEPS nlohmann_json::nlohmann_json)
    add_dependencies(automata_${stem} cottl)
  else()
    cottl_test(automata_${stem} SOURCES ${src} DEPS cottl_automata)
  endif()
endforeach()
