cottl_test(base_test SOURCES text_test.cpp error_test.cpp DEPS cottl_base)
