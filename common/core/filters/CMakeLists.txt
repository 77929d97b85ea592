omni_core_module(filters SOURCES parameter_checks.cpp kalman_filter.cpp hinf_filter.cpp ball_tracker.cpp)
