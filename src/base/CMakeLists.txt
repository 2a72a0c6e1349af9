cottl_module(base
  SOURCES error.cpp assert.cpp paths.cpp text.cpp
  DEPS tl::expected)
