# Google Benchmark targets (built with -DSAILFORCE_BUILD_BENCHMARKS=ON). No timing assertions in
# tests: performance lives here. Run e.g.
#   bench_radiation --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
find_package(benchmark REQUIRED)

add_executable(bench_radiation bench_radiation.cpp)
target_link_libraries(bench_radiation PRIVATE sailforce::radiation benchmark::benchmark)

add_executable(bench_steering bench_steering.cpp)
target_link_libraries(bench_steering PRIVATE sailforce::steering benchmark::benchmark)
