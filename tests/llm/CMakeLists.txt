# The loopback server is shared with the pipeline tests.
add_library(cottl_test_fake_server STATIC fake_server.cpp)
target_include_directories(cottl_test_fake_server PUBLIC ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(cottl_test_fake_server PUBLIC nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE PkgConfig::HTTPLIB)

cottl_test(llm_openai_test SOURCES openai_test.cpp DEPS cottl_llm cottl_test_fake_server)
cottl_test(llm_replay_test SOURCES replay_test.cpp DEPS cottl_llm cottl_test_fake_server)
