fabricqa_add_test(test_surface SOURCES test_height_map.cpp test_reconstruction_geometry.cpp DEPS fabricqa::surface)
