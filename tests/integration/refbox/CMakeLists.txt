# omni-refbox (tools/refbox) over real TCP: raw base-station clients, the arbiter's calls on the
# field domain, and the real referee_bridge (services/referee_bridge) reading its referee/state on
# the team domain. Each test holds its own block of domain ids (and ports derived from it).
find_package(nlohmann_json REQUIRED)

if(TARGET referee_bridge)
  set(omni_refbox_test_bridge "$<TARGET_FILE:referee_bridge>")
else()
  set(omni_refbox_test_bridge "${CMAKE_BINARY_DIR}/bin/referee_bridge")
endif()

add_library(omni_refbox_test_harness STATIC refbox_harness.cpp)
target_include_directories(omni_refbox_test_harness PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(omni_refbox_test_harness
  PUBLIC omni_integration_support nlohmann_json::nlohmann_json GTest::gtest)
target_compile_definitions(omni_refbox_test_harness PUBLIC
  OMNI_REFBOX_BIN="$<TARGET_FILE:omni-refbox>"
  OMNI_REFEREE_BRIDGE_BIN="${omni_refbox_test_bridge}")
omni_warnings(omni_refbox_test_harness)

omni_test(test_refbox_tcp
  SOURCES test_refbox_tcp.cpp ${omni_dds_test_sanitizer_sources}
  LIBS omni_refbox_test_harness
  LABELS integration
  TIMEOUT 120)
add_dependencies(test_refbox_tcp omni-refbox)

if(TARGET referee_bridge)
  omni_test(test_refbox_bridge
    SOURCES test_refbox_bridge.cpp ${omni_dds_test_sanitizer_sources}
    LIBS omni_refbox_test_harness
    LABELS integration
    TIMEOUT 120)
  add_dependencies(test_refbox_bridge omni-refbox referee_bridge)
endif()
