omni_core_module(kinematics
  SOURCES three_wheel.cpp actuator.cpp saturation.cpp dynamics.cpp
  DEPS geometry)
