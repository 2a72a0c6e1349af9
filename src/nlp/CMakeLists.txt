# Globbed so that the grounding and the semantic-role files can grow independently.
file(GLOB COTTL_NLP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
cottl_module(nlp
  SOURCES ${COTTL_NLP_SOURCES}
  DEPS cottl_ltl nlohmann_json::nlohmann_json
  PRIVATE_DEPS tomlplusplus::tomlplusplus)
