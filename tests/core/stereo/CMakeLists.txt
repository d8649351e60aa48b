fabricqa_add_test(test_stereo
  SOURCES test_bspline.cpp test_cost_filter.cpp test_evaluate.cpp test_match_contract.cpp test_match_accuracy.cpp
          test_narrow_fit.cpp test_contrast_normalize.cpp test_peak_rows.cpp test_segment_planes.cpp test_cross_scale.cpp test_validity.cpp test_weighted_median.cpp test_grey.cpp
  DEPS fabricqa::stereo)
# Surface accuracy on the simulated rig (needs the whole reconstruction path).
if(TARGET fabricqa_pipeline)
  fabricqa_add_test(test_stereo_simulated SOURCES test_simulated_specimen.cpp DEPS fabricqa::pipeline)
endif()
