# Device code: the TMC200 motor board (protocol, serial transport, driver, emulator).
add_subdirectory(tmc200)
