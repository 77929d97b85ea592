omni_test(test_core_kinematics
  SOURCES test_three_wheel.cpp test_actuator.cpp test_saturation.cpp test_dynamics.cpp
  LIBS omni_core_kinematics
  LABELS unit)
