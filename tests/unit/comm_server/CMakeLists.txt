omni_test(test_comm_server
  SOURCES test_comm_server.cpp
  LIBS omni_comm_server_logic
  LABELS unit)
# The example config in deploy/config is read as the service reads it.
target_compile_definitions(test_comm_server PRIVATE OMNI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
