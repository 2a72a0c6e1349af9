cottl_module(pipeline
  SOURCES prompt.cpp extract.cpp verify.cpp vote.cpp cot_tl.cpp
  DEPS cottl_llm cottl_rules cottl_automata cottl_nlp
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
