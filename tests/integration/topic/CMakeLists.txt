# omni-topic (tools/topic): its JSON, rate and listing logic against the IDL files, and the tool
# itself against a real writer process on the test's own block of domain ids.

find_package(nlohmann_json REQUIRED)

omni_test(test_topic_logic
  SOURCES test_topic_logic.cpp
  LIBS omni_topic_tool omni_integration_support
  LABELS integration
  TIMEOUT 60)
target_compile_definitions(test_topic_logic PRIVATE OMNI_IDL_DIR="${PROJECT_SOURCE_DIR}/idl")

# The writer the tool is pointed at.
add_executable(omni_topic_test_writer topic_test_writer.cpp ${omni_dds_test_sanitizer_sources})
target_link_libraries(omni_topic_test_writer PRIVATE omni_dds)
target_include_directories(omni_topic_test_writer PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
set_target_properties(omni_topic_test_writer PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tests")
omni_warnings(omni_topic_test_writer)

omni_test(test_topic_tool
  SOURCES test_topic_tool.cpp ${omni_dds_test_sanitizer_sources}
  LIBS omni_integration_support nlohmann_json::nlohmann_json
  LABELS integration
  TIMEOUT 60)
target_include_directories(test_topic_tool PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(test_topic_tool PRIVATE
  OMNI_TOPIC_TOOL="$<TARGET_FILE:omni-topic>"
  OMNI_TOPIC_TEST_WRITER="$<TARGET_FILE:omni_topic_test_writer>")
add_dependencies(test_topic_tool omni-topic omni_topic_test_writer)
