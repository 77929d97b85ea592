# The TMC200 motor board. Headers are included as "tmc200/<file>.hpp"; namespace omni::hw::tmc200.
#
# omni_tmc200_codec: the protocol as pure functions (standard library only; tests/fuzz compiles
#   these two sources with clang++ directly, so keep them free of other dependencies).
# omni_tmc200: codec + units, kicker timing, odometry, the POSIX serial port and the driver.
# omni_tmc200_emulator: the board model and its pty host (field_sim, tests, the emulator tool).

set(OMNI_TMC200_CODEC_SOURCES
  "${CMAKE_CURRENT_SOURCE_DIR}/codec.cpp"
  "${CMAKE_CURRENT_SOURCE_DIR}/line_assembler.cpp"
  CACHE INTERNAL "Pure TMC200 codec sources (for the fuzzer)")

add_library(omni_tmc200_codec STATIC ${OMNI_TMC200_CODEC_SOURCES})
target_include_directories(omni_tmc200_codec PUBLIC "${PROJECT_SOURCE_DIR}/hw")
omni_warnings(omni_tmc200_codec)

add_library(omni_tmc200 STATIC
  units.cpp
  kicker.cpp
  odometry.cpp
  serial_port.cpp
  driver.cpp
)
target_link_libraries(omni_tmc200 PUBLIC omni_tmc200_codec omni_core_kinematics omni_core_geometry)
omni_warnings(omni_tmc200)

add_library(omni_tmc200_emulator STATIC
  motor_model.cpp
  emulator.cpp
  emulator_host.cpp
)
target_link_libraries(omni_tmc200_emulator PUBLIC omni_tmc200)
omni_warnings(omni_tmc200_emulator)
