# Integration tests: real Fast DDS between real processes on loopback / shared memory, each test
# on its own block of domain ids (support/domain_slot.hpp).

set(OMNI_DDS_PROFILES_SOURCE "${PROJECT_SOURCE_DIR}/deploy/dds/omniteam_profiles.xml")

# Shared by the integration tests: domain slots, child processes, sample messages.
add_library(omni_integration_support STATIC
  support/domain_slot.cpp
  support/samples.cpp
)
target_include_directories(omni_integration_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(omni_integration_support PUBLIC omni_dds omni_msgs omni_process)
omni_warnings(omni_integration_support)

# Under sanitizers, Fast DDS 2.9 itself trips one ASan check (see the file); every DDS test
# program carries the option that silences exactly that check.
set(omni_dds_test_sanitizer_sources "")
if(OMNI_SANITIZE)
  set(omni_dds_test_sanitizer_sources "${CMAKE_CURRENT_SOURCE_DIR}/support/sanitizer_options.cpp")
endif()

# The second process of the DDS tests: echoes one topic from one domain to another.
add_executable(omni_dds_peer dds_peer.cpp ${omni_dds_test_sanitizer_sources})
target_link_libraries(omni_dds_peer PRIVATE omni_dds)
set_target_properties(omni_dds_peer PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tests")
omni_warnings(omni_dds_peer)

omni_test(test_dds_roundtrip
  SOURCES test_dds_roundtrip.cpp ${omni_dds_test_sanitizer_sources}
  LIBS omni_integration_support
  LABELS integration
  TIMEOUT 60)
target_compile_definitions(test_dds_roundtrip PRIVATE
  OMNI_DDS_PEER="$<TARGET_FILE:omni_dds_peer>"
  OMNI_DDS_PROFILES_SOURCE="${OMNI_DDS_PROFILES_SOURCE}")
add_dependencies(test_dds_roundtrip omni_dds_peer)

omni_test(test_dds_config
  SOURCES test_dds_config.cpp ${omni_dds_test_sanitizer_sources}
  LIBS omni_integration_support
  LABELS integration
  TIMEOUT 60)
target_compile_definitions(test_dds_config PRIVATE
  OMNI_DDS_PROFILES_SOURCE="${OMNI_DDS_PROFILES_SOURCE}")
add_subdirectory(tmc200)
add_subdirectory(topic)
add_subdirectory(stack)
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/match/CMakeLists.txt")
  add_subdirectory(match)
endif()
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/refbox/CMakeLists.txt")
  add_subdirectory(refbox)
endif()
