omni_test(test_field_sim
  SOURCES test_config.cpp test_robot_motion.cpp test_ball.cpp test_collisions.cpp
          test_sensors.cpp test_commands.cpp test_lockstep_gate.cpp test_determinism.cpp
  LIBS omni_field_sim_logic
  LABELS unit)
