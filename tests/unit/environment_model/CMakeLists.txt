omni_test(test_environment_model
  SOURCES test_odometry_integrator.cpp test_environment_model.cpp test_environment_model_config.cpp
    test_ball_model.cpp
  LIBS omni_environment_model_logic
  LABELS unit)
target_compile_definitions(test_environment_model PRIVATE OMNI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
