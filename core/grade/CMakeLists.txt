fabricqa_add_library(grade
  SOURCES grade_scale.cpp feature_table.cpp projection.cpp svm_classifier.cpp grade_model.cpp cross_validation.cpp
          model_registry.cpp grading_resolution.cpp
  DEPS fabricqa::common fabricqa::jobs Eigen3::Eigen
  PRIVATE_DEPS libsvm::svm)
