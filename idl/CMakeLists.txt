# DDS message types. fastddsgen turns the IDL files into C++ at build time, into the build tree
# (never into the source tree, never committed), and the result becomes the static library
# omni_msgs. Users include the generated headers as "msg/<file>.h" and "msg/<file>PubSubTypes.h".
#
# fastddsgen 2.3 also emits the files of every IDL a file #includes, so one invocation has to
# produce all of them (per-file invocations would write the same outputs twice). It writes into a
# scratch directory first; generate_msgs.cmake copies only files whose content changed into
# generated/msg, and since Ninja re-stats custom command outputs, an edit of one IDL file
# recompiles only the generated sources that really changed.

find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_program(OMNI_FASTDDSGEN fastddsgen REQUIRED)

# One file per message family; basic_types.idl holds what the others share.
set(OMNI_IDL_FILES
  basic_types
  camera_image
  vision_features
  odometry
  robot_status
  drive_command
  world_model
  team_mate
  referee
  sim_tick
  health
  sim
  match
)

set(omni_gen_root "${CMAKE_CURRENT_BINARY_DIR}/generated")
set(omni_gen_dir "${omni_gen_root}/msg")
set(omni_gen_scratch "${CMAKE_CURRENT_BINARY_DIR}/fastddsgen_scratch")

set(omni_idl_inputs "")
set(omni_gen_outputs "")
set(omni_gen_sources "")
foreach(name IN LISTS OMNI_IDL_FILES)
  list(APPEND omni_idl_inputs "${CMAKE_CURRENT_SOURCE_DIR}/${name}.idl")
  foreach(suffix ".h" ".cxx" "PubSubTypes.h" "PubSubTypes.cxx")
    list(APPEND omni_gen_outputs "${omni_gen_dir}/${name}${suffix}")
  endforeach()
  list(APPEND omni_gen_sources "${omni_gen_dir}/${name}.cxx" "${omni_gen_dir}/${name}PubSubTypes.cxx")
endforeach()

string(REPLACE ";" "," omni_idl_names "${OMNI_IDL_FILES}")
add_custom_command(
  OUTPUT ${omni_gen_outputs}
  COMMAND "${CMAKE_COMMAND}" -DFASTDDSGEN=${OMNI_FASTDDSGEN} -DIDL_DIR=${CMAKE_CURRENT_SOURCE_DIR}
          -DNAMES=${omni_idl_names} -DSCRATCH=${omni_gen_scratch} -DDEST=${omni_gen_dir}
          -P "${CMAKE_CURRENT_SOURCE_DIR}/generate_msgs.cmake"
  DEPENDS ${omni_idl_inputs} "${CMAKE_CURRENT_SOURCE_DIR}/generate_msgs.cmake"
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
  COMMENT "fastddsgen: generating the omniteam message types"
  VERBATIM
)

add_library(omni_msgs STATIC ${omni_gen_sources})
# SYSTEM: the generated headers are third-party style code; the project's warning flags (and
# -Werror) stay away from them, here and in every target that includes them. omni_warnings() is
# deliberately not applied to this target.
target_include_directories(omni_msgs SYSTEM PUBLIC "${omni_gen_root}")
target_link_libraries(omni_msgs PUBLIC fastrtps fastcdr)
