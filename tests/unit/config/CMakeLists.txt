# deploy/config/robot.yaml against every robot process's real key declarations.
omni_test(test_robot_yaml
  SOURCES test_robot_yaml.cpp
  LIBS omni_tactics_logic omni_robot_server_logic omni_comm_server_logic
       omni_environment_model_logic omni_image_server_logic omni_image_processor_logic
  LABELS unit)
target_compile_definitions(test_robot_yaml PRIVATE OMNI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
