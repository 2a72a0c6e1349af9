cottl_test(planner_map_test SOURCES map_test.cpp DEPS cottl_planner)
cottl_test(planner_product_test SOURCES product_test.cpp DEPS cottl_planner)
cottl_test(planner_plan_test SOURCES plan_test.cpp DEPS cottl_planner)
