cottl_test(rules_translator_test SOURCES translator_test.cpp DEPS cottl_rules)
cottl_test(rules_conventions_test SOURCES conventions_test.cpp DEPS cottl_rules)
cottl_test(rules_dev_accuracy_test SOURCES dev_accuracy_test.cpp DEPS cottl_rules LABELS data)
