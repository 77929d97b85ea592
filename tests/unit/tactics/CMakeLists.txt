omni_test(test_tactics
  SOURCES test_tactics.cpp test_tactics_config.cpp test_tactics_chain.cpp test_tactics_nmpc.cpp
  LIBS omni_tactics_logic omni_environment_model_logic
  LABELS unit)
target_compile_definitions(test_tactics PRIVATE OMNI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/play/CMakeLists.txt")
  add_subdirectory(play)
endif()
