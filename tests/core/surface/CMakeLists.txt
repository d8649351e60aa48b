fabricqa_add_test(test_surface SOURCES test_height_map.cpp DEPS fabricqa::surface)
