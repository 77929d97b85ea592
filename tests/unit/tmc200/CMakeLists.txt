omni_test(test_tmc200
  SOURCES test_codec.cpp test_line_assembler.cpp test_units_kicker_odometry.cpp test_emulator.cpp
          test_driver_pty.cpp
  LIBS omni_tmc200_emulator
  LABELS unit
  TIMEOUT 60)
