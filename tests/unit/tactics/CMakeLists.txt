omni_test(test_tactics
  SOURCES test_tactics.cpp test_tactics_config.cpp test_tactics_chain.cpp
  LIBS omni_tactics_logic omni_environment_model_logic
  LABELS unit)
target_compile_definitions(test_tactics PRIVATE OMNI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
