# Google Benchmark programs and the comparison harness.
