fabricqa_add_test(test_surface SOURCES test_height_map.cpp test_reconstruction_geometry.cpp test_ply_writer.cpp DEPS fabricqa::surface)
