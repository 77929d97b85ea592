omni_test(test_core_dribbling
  SOURCES test_point_e.cpp test_ball_relative_motion.cpp test_dribble_orientation.cpp
  LIBS omni_core_dribbling
  LABELS unit)
