# Benchmarks (Google Benchmark): printed figures, never asserted. Run build/bench/<name>;
# `--benchmark_repetitions=5 --benchmark_report_aggregates_only=true` prints medians.
omni_bench(bench_core_motion SOURCES bench_core_motion.cpp LIBS omni_core_control omni_core_kinematics)
omni_bench(bench_core_filters SOURCES bench_core_filters.cpp LIBS omni_core_filters)
omni_bench(bench_core_planning SOURCES bench_core_planning.cpp LIBS omni_core_planning)

# Cross-process DDS latency (needs the integration tests' echo peer).
if(TARGET omni_dds_peer)
  add_executable(bench_dds_latency bench_dds_latency.cpp)
  target_link_libraries(bench_dds_latency PRIVATE omni_dds omni_msgs omni_eval omni_process)
  target_compile_definitions(bench_dds_latency PRIVATE OMNI_DDS_PEER="$<TARGET_FILE:omni_dds_peer>")
  set_target_properties(bench_dds_latency PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bench")
  add_dependencies(bench_dds_latency omni_dds_peer)
  omni_warnings(bench_dds_latency)
endif()

# Lockstep speed of whole simulations (field_sim + robot stacks as processes).
if(TARGET omni_experiment_logic AND TARGET field_sim)
  add_executable(bench_lockstep_speed bench_lockstep_speed.cpp)
  target_link_libraries(bench_lockstep_speed PRIVATE omni_experiment_logic omni_dds omni_msgs omni_eval)
  set_target_properties(bench_lockstep_speed PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bench")
  omni_warnings(bench_lockstep_speed)
endif()

# NMPC solve times (thesis ch. 5.6), with and without a getrusage override (fast_getrusage.cpp,
# linked into this program only) that measures what Ipopt 3.11's internal timers cost.
omni_bench(bench_core_nmpc SOURCES bench_core_nmpc.cpp fast_getrusage.cpp
           LIBS omni_core_nmpc omni_core_kinematics)
