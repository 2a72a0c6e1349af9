cottl_test(pipeline_extract_test SOURCES extract_test.cpp DEPS cottl_pipeline)
cottl_test(pipeline_verify_test SOURCES verify_test.cpp DEPS cottl_pipeline)
cottl_test(pipeline_vote_test SOURCES vote_test.cpp DEPS cottl_pipeline)
cottl_test(pipeline_prompt_test SOURCES prompt_test.cpp DEPS cottl_pipeline)
cottl_test(pipeline_cot_tl_test SOURCES cot_tl_test.cpp DEPS cottl_pipeline cottl_test_fake_server)
cottl_test(pipeline_examples_test SOURCES examples_test.cpp DEPS cottl_pipeline LABELS fast data)
cottl_test(pipeline_common_backend_test
  SOURCES common_backend_test.cpp ${CMAKE_SOURCE_DIR}/tools/cottl/common_backend.cpp
  DEPS cottl_pipeline cottl_rules cottl_test_fake_server CLI11::CLI11)
target_include_directories(pipeline_common_backend_test PRIVATE ${CMAKE_SOURCE_DIR}/tools/cottl)
