# common/core: the thesis' models, controllers, filters and planners. Eigen only; no I/O,
# no threads, no globals. One library per module (in dependency order); omni_core links them all.
foreach(dir geometry kinematics paths control filters dribbling planning nmpc)
  add_subdirectory(${dir})
endforeach()

add_library(omni_core INTERFACE)
get_property(modules GLOBAL PROPERTY OMNI_CORE_MODULES)
target_link_libraries(omni_core INTERFACE ${modules})
