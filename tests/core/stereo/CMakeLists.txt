fabricqa_add_test(test_stereo
  SOURCES test_bspline.cpp test_evaluate.cpp test_match_contract.cpp test_match_accuracy.cpp
  DEPS fabricqa::stereo)
