omni_core_module(control
  SOURCES translation_input.cpp orthogonal_projection.cpp virtual_vehicle.cpp rotation_pd.cpp
          desired_orientation.cpp path_follower.cpp
  DEPS geometry paths kinematics)
