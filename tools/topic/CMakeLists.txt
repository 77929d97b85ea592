# omni-topic: `ros2 topic` for this stack (list, echo, hz). The JSON of every message type, the
# discovery listing and the rate statistics are a library, tested in tests/integration/topic.
add_library(omni_topic_tool STATIC
  message_json.cpp
  discovery_graph.cpp
  rate_stats.cpp
  commands.cpp
)
target_include_directories(omni_topic_tool PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(omni_topic_tool PUBLIC omni_dds nlohmann_json::nlohmann_json)
omni_warnings(omni_topic_tool)

add_executable(omni-topic main.cpp)
target_link_libraries(omni-topic PRIVATE omni_topic_tool CLI11::CLI11)
omni_warnings(omni-topic)
