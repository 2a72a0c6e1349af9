cottl_test(ltl_formula_test SOURCES formula_test.cpp DEPS cottl_ltl)
