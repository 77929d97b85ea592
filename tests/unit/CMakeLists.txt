foreach(dir geometry kinematics paths control filters dribbling planning)
  add_subdirectory(core/${dir})
endforeach()
foreach(dir eval tools frame field_sim tmc200 robot_server comm_server image_server image_processor
            environment_model tactics config)
  add_subdirectory(${dir})
endforeach()
