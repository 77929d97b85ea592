# common/core: the thesis' models, controllers, filters and planners. Eigen only; no I/O,
# no threads, no globals. One library per module; omni_core links them all.
set(OMNI_CORE_MODULE_DIRS geometry kinematics paths control filters dribbling planning)
foreach(dir IN LISTS OMNI_CORE_MODULE_DIRS)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()

add_library(omni_core INTERFACE)
get_property(modules GLOBAL PROPERTY OMNI_CORE_MODULES)
target_link_libraries(omni_core INTERFACE ${modules})
