# Runs fastddsgen on the omniteam IDL files and updates the generated sources that changed.
# Called by idl/CMakeLists.txt at build time:
#   cmake -DFASTDDSGEN=<exe> -DIDL_DIR=<dir> -DNAMES=a,b,... -DSCRATCH=<dir> -DDEST=<dir>
#         -P generate_msgs.cmake
#
# fastddsgen 2.3 writes Java object hash codes into comments of the generated .cxx files
# ("PrimitiveTypeCode@55b0dcab"), different on every run. They are stripped, and a file in DEST
# is rewritten only when its content really changed, so that regenerating after an IDL edit
# recompiles only what the edit affected.

string(REPLACE "," ";" names "${NAMES}")
set(idl_files "")
foreach(name IN LISTS names)
  list(APPEND idl_files "${IDL_DIR}/${name}.idl")
endforeach()

file(REMOVE_RECURSE "${SCRATCH}")
file(MAKE_DIRECTORY "${SCRATCH}" "${DEST}")
# -replace: overwrite existing files; -cs: case-sensitive IDL (field names that differ only in
# case stay distinct, as in C++); -I: resolve the #includes between the IDL files. No -example,
# no -typeobject: only the types and their PubSubTypes.
execute_process(
  COMMAND "${FASTDDSGEN}" -replace -cs -d "${SCRATCH}" -I "${IDL_DIR}" ${idl_files}
  WORKING_DIRECTORY "${SCRATCH}"
  RESULT_VARIABLE result
  OUTPUT_VARIABLE output
  ERROR_VARIABLE output)
if(NOT result EQUAL 0 OR output MATCHES "error:")
  message(FATAL_ERROR "fastddsgen failed (${result}):\n${output}")
endif()

foreach(name IN LISTS names)
  foreach(suffix ".h" ".cxx" "PubSubTypes.h" "PubSubTypes.cxx")
    set(generated "${SCRATCH}/${name}${suffix}")
    if(NOT EXISTS "${generated}")
      message(FATAL_ERROR "fastddsgen did not produce ${name}${suffix}")
    endif()
    file(READ "${generated}" content)
    string(REGEX REPLACE "(com\\.eprosima\\.[A-Za-z.]+)@[0-9a-f]+" "\\1" content "${content}")
    set(target "${DEST}/${name}${suffix}")
    if(EXISTS "${target}")
      file(READ "${target}" previous)
      if(previous STREQUAL content)
        continue()
      endif()
    endif()
    file(WRITE "${target}" "${content}")
  endforeach()
endforeach()
