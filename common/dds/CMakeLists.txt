# omni_dds: the Fast DDS glue of the stack (participants from the XML profiles in deploy/dds,
# the domain ids, the topic table, typed writers/readers, SIGINT/SIGTERM shutdown).
# Headers are included as "dds/<file>.hpp"; the generated message headers as "msg/<file>.h".

set(OMNI_DDS_PROFILES_SOURCE "${PROJECT_SOURCE_DIR}/deploy/dds/omniteam_profiles.xml")

add_library(omni_dds STATIC
  domains.cpp
  topics.cpp
  qos.cpp
  participant.cpp
  shutdown.cpp
)
target_include_directories(omni_dds PUBLIC "${PROJECT_SOURCE_DIR}/common")
target_link_libraries(omni_dds PUBLIC omni_msgs fastrtps fastcdr)
# The build tree's default profiles file; an installed stack finds its copy next to the binaries.
target_compile_definitions(omni_dds PRIVATE OMNI_DDS_SOURCE_PROFILES="${OMNI_DDS_PROFILES_SOURCE}")
omni_warnings(omni_dds)

install(FILES "${OMNI_DDS_PROFILES_SOURCE}" DESTINATION share/omniteam/dds)
