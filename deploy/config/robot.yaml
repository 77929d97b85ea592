# omniteam: example configuration of one robot (the format; the values are the thesis' where it
# gives them).
#
# Every process of the robot is started with --config deploy/config/robot.yaml. Each one checks
# the shared keys at the top and its own section (tactics, robot_server, ...) and skips the
# sections of the other processes. A key that is unknown, misspelt, of the wrong type or out of
# range stops the process with exit code 2 and one line naming the file, line, key path and the
# expected value, e.g.
#   tactics: config error: deploy/config/robot.yaml:32: tactics.controller: expected one of op|vv, got 'xx'
#
# Merge order: each process's built-in defaults < this file < --set KEY=VALUE < --team / --robot.
# `<process> --config FILE --print-config` prints the effective values with where each came
# from and what it means.
#
# Units are SI (m, s, rad, m/s) unless the comment says otherwise. Keys are nested by
# indentation; on the command line they are joined by dots (--set tactics.desired_speed=1.5).
# Lists are YAML lists of numbers: [1, 2.5] or one "- value" per line.

# --- shared by every process ---------------------------------------------------------------

team:
  slot: 0            # 0 or 1: the team's slot in the match; selects the team DDS domain
  name: attempto     # shown in the log lines
robot: 2             # 1..8, the shirt number; a launcher usually gives it with --robot N
time:
  mode: realtime     # realtime: the camera's 50 Hz frames pace the 20 ms cycle
                     # lockstep: time comes from the simulator's messages (field_sim)

# --- tactics: behaviours, path planning and motion control (thesis ch. 4, 5, 7) -----------

tactics:
  controller: op           # path following: op = orthogonal projection (ch. 4.2.2)
                           #                 vv = virtual vehicle (ch. 4.2.3)
  method: nonlinear        # nonlinear (ch. 4) | nmpc (ch. 5)
  desired_speed: 1.0       # v_d [m/s], 0 .. 2.2 (ch. 4.4 drives the eight path at 1 m/s)
  path_gain: 2.5           # k [1/m] of the orthogonal projection (4.11)
  rotation_gains: [4.15, 3.0]   # rotation PD k1 [1/s], k2 [s] (4.25)
  dribbling: true          # whether the robot may dribble the ball (ch. 7)
  nmpc:
    horizon_steps: 3       # T_p = T_c = horizon_steps * step (ch. 5.6: 3 tau)
    step: 0.2              # tau [s]

# --- robot_server: the TMC200 motor board (serial protocol, odometry, kicker, watchdog) ----

robot_server:
  device: /dev/ttyUSB0     # serial port of the board (a pseudo-terminal in simulation)
  baud: 57600              # 50 motor commands per second fit at 57,600 baud
  wheel_distance: 0.195    # L_w [m]: 0.195 field player, 0.21 goalkeeper
  max_wheel_speed: 1.9     # wheel speed limit [m/s]
  watchdog_timeout: 0.1    # [s] the motors stop when no drive command came for this long

# --- environment_model: self-localization, ball and obstacle tracking (ch. 6) --------------

environment_model:
  ball_filter: hinf        # hinf = H-infinity filter (ch. 6.3) | kalman (ch. 6.2)
  measurement_noise: [0.05, 0.05]   # standard deviation of a ball position, x and y [m]
  ball_timeout: 0.5        # [s] a ball not seen for this long is reported lost
  max_obstacles: 10        # obstacles tracked at once
