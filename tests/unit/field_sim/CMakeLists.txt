omni_test(test_field_sim
  SOURCES test_config.cpp test_robot_motion.cpp test_ball.cpp test_collisions.cpp
          test_sensors.cpp test_commands.cpp test_lockstep_gate.cpp test_determinism.cpp
  LIBS omni_field_sim_logic
  LABELS unit)

# The kick through the serial path: robot_server's board adapter against field_sim's bridge.
omni_test(test_field_sim_board
  SOURCES test_board_kick.cpp
  LIBS omni_field_sim_node omni_robot_server_board
  LABELS unit
  TIMEOUT 60)

# sim/control applied to the simulation (the process's node library).
omni_test(test_field_sim_control
  SOURCES test_sim_control.cpp
  LIBS omni_field_sim_node
  LABELS unit)
