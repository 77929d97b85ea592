omni_test(test_image_server
  SOURCES test_image_server.cpp
  LIBS omni_image_server_logic
  LABELS unit)
target_compile_definitions(test_image_server PRIVATE OMNI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
