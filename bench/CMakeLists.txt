# Benchmarks (Google Benchmark); see docs/performance.md.
