cottl_module(planner
  SOURCES explain.cpp map.cpp plan.cpp product.cpp svg.cpp
  DEPS cottl_automata cottl_ltl
  PRIVATE_DEPS tomlplusplus::tomlplusplus)
