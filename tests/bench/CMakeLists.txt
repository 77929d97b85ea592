# Benchmarks (Google Benchmark): printed figures, never asserted.
