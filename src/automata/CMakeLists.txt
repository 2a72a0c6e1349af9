# The automata engine: LTL to TGBA, emptiness, satisfiability/equivalence, products, output.
file(GLOB COTTL_AUTOMATA_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
cottl_module(automata
  SOURCES ${COTTL_AUTOMATA_SOURCES}
  DEPS cottl_ltl)
