# Every <name>_test.cpp here is its own test executable nlp_<name>_test.
file(GLOB COTTL_NLP_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src IN LISTS COTTL_NLP_TESTS)
  get_filename_component(stem ${src} NAME_WE)
  cottl_test(nlp_${stem} SOURCES ${src} DEPS cottl_nlp)
endforeach()
