cottl_module(ltl
  SOURCES formula.cpp parse.cpp parse_infix.cpp parse_prefix.cpp print.cpp lasso.cpp
          rewrite.cpp random.cpp
  DEPS cottl_base)
