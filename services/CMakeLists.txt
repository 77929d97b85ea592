# One folder per process: main.cpp (wiring only) + the service's logic library.
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/field_sim/CMakeLists.txt")
  add_subdirectory(field_sim)
endif()
