omni_test(test_robot_server
  SOURCES test_robot_server.cpp test_settings.cpp test_tmc200_board_pty.cpp
  LIBS omni_robot_server_board omni_tmc200_emulator
  LABELS unit
  TIMEOUT 60)
# The example config in deploy/config is read as the service reads it.
target_compile_definitions(test_robot_server PRIVATE OMNI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
