fabricqa_add_test(test_pilling SOURCES test_pilling.cpp DEPS fabricqa::pilling)
