cottl_module(llm
  SOURCES backend.cpp openai.cpp replay.cpp
  DEPS cottl_base nlohmann_json::nlohmann_json
  PRIVATE_DEPS CURL::libcurl Threads::Threads)
