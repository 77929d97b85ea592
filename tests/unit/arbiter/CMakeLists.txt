omni_test(test_arbiter
  SOURCES test_arbiter_game.cpp test_arbiter_stats.cpp
  LIBS omni_arbiter_logic
  LABELS unit)
