# Command-line tools built into build/bin.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
add_subdirectory(sim_demo)
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/tmc200/CMakeLists.txt" AND TARGET omni_tmc200)
  add_subdirectory(tmc200)
endif()
