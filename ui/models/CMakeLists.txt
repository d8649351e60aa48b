# Tools > Grade Models (issues 6 and 7, retraining): installed models per scale, the training set,
# refit and activation in the job queue. A library of its own; the main window links it.
set(FABRICQA_UI_MODELS_SOURCES model_jobs.cpp model_summary.cpp models_window.cpp models_window_training.cpp
    training_set.cpp)
fabricqa_add_library(ui_models
  SOURCES ${FABRICQA_UI_MODELS_SOURCES}
  DEPS fabricqa::common fabricqa::jobs fabricqa::grade fabricqa::wrinkle fabricqa::store Qt6::Core Qt6::Widgets)
set_target_properties(fabricqa_ui_models PROPERTIES AUTOMOC ON)
