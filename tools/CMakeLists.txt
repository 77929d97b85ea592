# Command-line tools built into build/bin.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
add_subdirectory(sim_demo)
add_subdirectory(launch)
add_subdirectory(experiment)
add_subdirectory(tmc200)
add_subdirectory(topic)
add_subdirectory(refbox)
