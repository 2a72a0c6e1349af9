# One test executable per source file of the eval module, and the CLI test (real processes).
foreach(name dataset error_kind store rate_limit lifted_cache runner summary report scripted
             progress_bar)
  cottl_test(eval_${name}_test SOURCES ${name}_test.cpp DEPS cottl_eval)
endforeach()
cottl_test(eval_cli_test SOURCES cli_test.cpp DEPS cottl_eval nlohmann_json::nlohmann_json)
add_dependencies(eval_cli_test cottl)
if(TARGET cottl_rules)
  cottl_test(eval_rules_cache_test SOURCES rules_cache_test.cpp DEPS cottl_eval cottl_rules
             LABELS data)
endif()
