omni_test(test_core_control
  SOURCES test_orthogonal_projection.cpp test_virtual_vehicle.cpp test_eight_path_following.cpp
          test_rotation_pd.cpp test_rotation_actuator.cpp test_desired_orientation.cpp
          test_path_follower.cpp
  LIBS omni_core_control omni_core_kinematics
  LABELS unit)
