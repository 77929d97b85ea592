# Benchmarks (Google Benchmark): printed figures, never asserted. Run build/bench/<name>;
# `--benchmark_repetitions=5 --benchmark_report_aggregates_only=true` prints medians.
omni_bench(bench_core_motion SOURCES bench_core_motion.cpp LIBS omni_core_control omni_core_kinematics)
omni_bench(bench_core_filters SOURCES bench_core_filters.cpp LIBS omni_core_filters)
omni_bench(bench_core_planning SOURCES bench_core_planning.cpp LIBS omni_core_planning)
