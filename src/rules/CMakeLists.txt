cottl_module(rules
  SOURCES conventions.cpp compose.cpp translator.cpp
  DEPS cottl_nlp cottl_automata)
