# One folder per process: main.cpp (wiring only) + the service's logic library.
add_subdirectory(field_sim)
add_subdirectory(robot_server)
add_subdirectory(image_server)
add_subdirectory(image_processor)
add_subdirectory(environment_model)
add_subdirectory(tactics)
add_subdirectory(comm_server)
add_subdirectory(arbiter)
