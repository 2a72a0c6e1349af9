# The evaluation harness: datasets, scoring, the results database, the lifted cache, reports.
file(GLOB COTTL_EVAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
cottl_module(eval
  SOURCES ${COTTL_EVAL_SOURCES}
  DEPS cottl_nlp cottl_automata
  PRIVATE_DEPS SQLite::SQLite3 nlohmann_json::nlohmann_json)
