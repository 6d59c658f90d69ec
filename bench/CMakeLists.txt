# Benchmarks (Google Benchmark); figures and the commands that made them: docs/performance.md.
add_executable(bench_fit fit_bench.cpp)
target_link_libraries(bench_fit PRIVATE accelcal::fit accelcal::io benchmark::benchmark)
accelcal_warnings(bench_fit)

add_executable(bench_monte_carlo monte_carlo_bench.cpp)
target_link_libraries(bench_monte_carlo PRIVATE accelcal::uncertainty benchmark::benchmark)
# The Monte Carlo kernels are the module's private headers.
target_include_directories(bench_monte_carlo PRIVATE ${PROJECT_SOURCE_DIR}/src)
accelcal_warnings(bench_monte_carlo)

add_executable(bench_analysis analysis_bench.cpp)
target_link_libraries(bench_analysis PRIVATE accelcal::fit accelcal::stats benchmark::benchmark)
accelcal_warnings(bench_analysis)

# One quick run of each benchmark in the test suite, so that a benchmark that no longer builds or
# runs is noticed; their figures are never asserted (speed is measured here, not tested).
if(ACCELCAL_BUILD_TESTS)
  foreach(b bench_fit bench_monte_carlo bench_analysis)
    add_test(NAME BenchSmoke.${b} COMMAND ${b} --benchmark_min_time=0.001)
  endforeach()
endif()
