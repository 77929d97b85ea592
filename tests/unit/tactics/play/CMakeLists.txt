omni_test(test_tactics_play
  SOURCES test_game_state.cpp test_role_assigner.cpp test_motion.cpp test_set_pieces.cpp
          test_goalkeeper.cpp test_attacker.cpp test_player.cpp test_play_config.cpp
  LIBS omni_tactics_logic omni_tactics_play
  LABELS unit)
target_compile_definitions(test_tactics_play PRIVATE OMNI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
