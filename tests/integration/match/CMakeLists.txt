# Simulated matches as real processes: field_sim, omni-refbox, the referee_bridges, the arbiter
# (or the test playing it) and the robot stacks in play mode (tools/match's launcher).
omni_test(test_match_play
  SOURCES test_match_play.cpp robot_probe.cpp ${omni_dds_test_sanitizer_sources}
  LIBS omni_integration_support omni_match_logic
  LABELS integration
  TIMEOUT 900
  SERIAL)
target_compile_definitions(test_match_play PRIVATE
  OMNI_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
  OMNI_TEST_LOG_DIR="${CMAKE_BINARY_DIR}/test-logs")
add_dependencies(test_match_play omni-match field_sim arbiter omni-refbox referee_bridge
                 robot_server image_server image_processor environment_model tactics comm_server)
