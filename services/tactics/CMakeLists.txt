# tactics: behaviours and motion control → robot/drive, team/intent.
add_subdirectory(play)
add_library(omni_tactics_logic STATIC tactics.cpp tactics_config.cpp nmpc_stats.cpp)
target_include_directories(omni_tactics_logic PUBLIC "${PROJECT_SOURCE_DIR}/services")
target_link_libraries(omni_tactics_logic
  PUBLIC omni_msgs omni_frame omni_core_control omni_core_paths omni_core_kinematics
         omni_core_nmpc omni_tactics_play)
omni_warnings(omni_tactics_logic)

add_executable(tactics main.cpp)
target_link_libraries(tactics PRIVATE omni_tactics_logic omni_service)
omni_warnings(tactics)
