# tactics' play mode: game states, roles and behaviours (no DDS; tests/unit/tactics/play).
add_library(omni_tactics_play STATIC
  play_params.cpp game_state.cpp role_assigner.cpp motion.cpp navigator.cpp dribbler.cpp
  skills.cpp goalkeeper.cpp field_player.cpp set_pieces.cpp input_checks.cpp player.cpp)
target_include_directories(omni_tactics_play PUBLIC "${PROJECT_SOURCE_DIR}/services")
target_link_libraries(omni_tactics_play
  PUBLIC omni_msgs omni_frame omni_core_control omni_core_paths omni_core_kinematics
         omni_core_planning omni_core_dribbling)
omni_warnings(omni_tactics_play)
