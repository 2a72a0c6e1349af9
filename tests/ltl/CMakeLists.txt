cottl_test(ltl_formula_test SOURCES formula_test.cpp DEPS cottl_ltl)
cottl_test(ltl_parse_test SOURCES parse_test.cpp DEPS cottl_ltl)
cottl_test(ltl_parse_infix_test SOURCES parse_infix_test.cpp DEPS cottl_ltl)
