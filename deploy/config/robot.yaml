# omniteam: example configuration of one robot (the format; the values are the thesis' where it
# gives them).
#
# Every process of the robot is started with --config deploy/config/robot.yaml. Each one checks
# the shared keys at the top and its own section (tactics, robot_server, ...) and skips the
# sections of the other processes. A key that is unknown, misspelt, of the wrong type or out of
# range stops the process with exit code 2 and one line naming the file, line, key path and the
# expected value, e.g.
#   tactics: config error: deploy/config/robot.yaml:32: tactics.controller: expected one of op|vv|nmpc-op|nmpc-vv, got 'xx'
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
                           #   nmpc-op / nmpc-vv = the NMPC of ch. 5 (Ipopt), op / vv fallback
  path_gain: 2.5           # k [1/m] of (4.11) (op), k1 of (4.22) (vv)
  # More keys, shown with their defaults (services/tactics/tactics_config.hpp):
  #   rotation_gains: [4.15, 0.2]   rotation PD k1 [1/s], k2 [s] (4.25); k2 > 0.0515 (ch. 4.3).
  #                             The thesis' k2 = 3 needs a rate without the chain's one-cycle
  #                             odometry delay; here it makes omega chatter (tactics.hpp)
  #   path: eight               eight | eight-dribbling | sinusoid | circle | line
  #   path_file: FILE           CSV of x,y waypoints [m], followed instead of path
  #   path_closed: false        the path_file's waypoints form a loop
  #   speed: 1.0                v_d [m/s], 0 .. 2.2 (ch. 4.4 drives the eight path at 1 m/s)
  #   orientation: constant     constant: theta_d = orientation_angle
  #                             dynamic: theta_d led by the path curvature (4.29)
  #   orientation_angle: 0.0    [rad]
  #   base: field_player        field_player (L_w 0.195 m) | goalkeeper (L_w 0.21 m)
  # NMPC (controller nmpc-op | nmpc-vv; thesis parameters of ch. 5.6):
  #   nmpc_horizon: 3           N = T_p/tau = T_c/tau, 1 .. 20
  #   nmpc_tau: 0.2             prediction sampling time tau [s]
  #   nmpc_delay: 0.04          delay compensation tau^c [s] (ch. 5.5.3; the thesis' 0.25 s was
  #                             its solver's delay, tactics.hpp kDefaultNmpcDelay)
  #   nmpc_time_cap: 0.015      longest solve [s]; slower: the op/vv command is sent (counted)
  #   nmpc_hessian: exact       exact | lbfgs (Ipopt's Hessian)
  #   nmpc_stats_file: FILE     solve statistics as JSON at exit (omni-experiment reads it)
  # Play mode (services/tactics/play): referee/state + team/mates + world/model -> drive, intent.
  #   mode: path                path = follow the path above | play = play the game
  #   goalkeeper_id: 1          the team's goalkeeper robot, 0: none (e.g. a 1 v 0 match)
  #   max_speed: 1.8            go-to speed cap [m/s]
  #   dribble_speed: 1.0        v_d of point E while dribbling [m/s] (ch. 7.5.4)
  #   dribble_gain: 0.2         k_theta of (7.22): theta_d = theta_P + k_theta c v^2 (ch. 7.4)
  #   ball_distance: 0.29       L of point E: robot centre to the held ball's centre [m]
  #   approach_distance: 0.6    approach point behind the ball [m]
  #   shoot_range: 5.0          shoot from at most this far from the goal [m]
  #   shoot_strength: 110       kick strengths 1..128 (field_sim: 10 m/s at 128)
  #   pass_strength_max: 80
  #   clear_strength: 80        the goalkeeper's clearance
  #   set_piece_distance: 3.3   distance from the ball at opponent set pieces (rule: 3 m)
  #   drop_ball_distance: 1.2   distance from the ball at a drop ball (rule: 1 m)
  #   restart_wait: 7.0         opponent restart: keep the distance at most this long [s]
  #   role_margin: 0.5          a role change must save this much [m] ...
  #   role_hold: 0.5            ... for this long [s]

# --- robot_server: the TMC200 motor board (serial protocol, odometry, kicker, watchdog) ----

robot_server:
  device: /dev/ttyUSB0     # serial port of the board; --port PATH overrides it, and with --sim
                           # the emulated board's pseudo-terminal comes from field_sim (sim/boards)
  baud: 57600              # 50 motor commands per second fit at 57,600 baud
  wheel_distance: 0.195    # L_w [m] of the real base: 0.195 field player, 0.21 goalkeeper
                           # (--sim: the base comes from sim/boards)
  max_wheel_speed: 1.9     # wheel speed limit [m/s] of the saturation allocation, at most 1.9
  # robot_server also reads these keys; the values shown are its defaults:
  #   priority: translation    # translation | rotation: the motion kept when the wheels
  #                            # saturate (ch. 3.5.2)
  #   command_timeout_ms: 100  # no valid drive command for this long: the wheels get 0
  #   answer_wait_ms: 50       # lockstep: wall-clock bound on the wait for the board's answer
  #   sim_board_timeout_s: 60  # --sim: how long to wait for the board on sim/boards

# --- comm_server: the bridge between the robot and its team (team domain) -----------------

comm_server:
  rate_hz: 10              # own team/mates samples per second of message time, at most 10
  intent_timeout_ms: 1000  # an older team/intent is sent as ROLE_NONE / INTENTION_IDLE

# --- environment_model: self-localization, ball and obstacle tracking (ch. 6) --------------

environment_model:
  ball_filter: hinf        # hinf = H-infinity filter (ch. 6.3) | kalman (ch. 6.2)
  measurement_noise: [0.05, 0.05]   # Kalman filter: standard deviation of a ball position, x and y [m]
  ball_timeout: 1.0        # [s] a ball not seen for this long is reported lost
  max_obstacles: 10        # obstacles reported at once
  # More keys, shown with their defaults (services/environment_model/environment_model_config.hpp):
  #   start_pose: [0, 0, 0]              [x m, y m, theta rad] where odometry starts
  #   odometry_noise: [0.001, 0.001, 0.001]   pose covariance growth per metre / radian
  #   ball_gate: 1.0                     [m] candidates this far from an established track are ignored

# --- image_server: the camera boundary ----------------------------------------------------

image_server:
  source: sim              # sim: the simulator's camera (sim/sensing + sim/tick on the field
                           # domain), the only source so far

# --- image_processor: vision features from the camera ---------------------------------------

image_processor:
  min_confidence: 0.0      # candidates below this confidence are not passed on (0 keeps all)

# --- referee_bridge: the team's TCP client of the MSL referee box (base station) -----------

referee_bridge:
  refbox: 127.0.0.1:28097  # the RefBox as HOST:PORT; --refbox HOST:PORT overrides it
  protocol: json           # json: RefBox 2.x (NUL-framed JSON) | legacy: one byte per command
  # More keys, shown with their defaults (services/referee_bridge/referee_bridge_settings.hpp):
  #   team_id: 224.16.32.127    the team's RefBox id until WELCOME names it; by default
  #                             224.16.32.127 for slot 0 and 224.16.32.127:1 for slot 1 (what a
  #                             local RefBox gives two LOCALHOST clients)
  #   legacy_cyan_slot: 0       legacy: the slot the upper-case (cyan) commands are for
  #   worldstate_hz: 10         worldstate messages per second to the box, 1 .. 20
  #   reconnect_initial_ms: 200 first reconnect delay; it doubles up to reconnect_max_ms
  #   reconnect_max_ms: 5000
