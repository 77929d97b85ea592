omni_core_module(dribbling SOURCES point_e.cpp ball_relative_motion.cpp dribble_orientation.cpp DEPS geometry)
