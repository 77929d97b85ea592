# The robot stack as real processes: field_sim + the six per-robot services in lockstep.
omni_test(test_stack_one_robot
  SOURCES test_one_robot.cpp ${omni_dds_test_sanitizer_sources}
  LIBS omni_integration_support omni_experiment_logic
  LABELS integration
  TIMEOUT 600)
target_compile_definitions(test_stack_one_robot PRIVATE
  OMNI_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
  OMNI_TEST_LOG_DIR="${CMAKE_BINARY_DIR}/test-logs")
add_dependencies(test_stack_one_robot field_sim robot_server image_server image_processor
                 environment_model tactics comm_server)
