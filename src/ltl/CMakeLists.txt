cottl_module(ltl
  SOURCES formula.cpp
  DEPS cottl_base)
