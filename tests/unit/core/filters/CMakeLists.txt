omni_test(test_core_filters
  SOURCES test_constant_velocity.cpp test_kalman_filter.cpp test_hinf_filter.cpp
          test_filter_comparison.cpp test_ball_tracker.cpp
  LIBS omni_core_filters
  LABELS unit)
