# Google Benchmark targets (built with -DSAILFORCE_BUILD_BENCHMARKS=ON). No timing assertions in
# tests: performance lives here. Run e.g.
#   bench_radiation --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
find_package(benchmark REQUIRED)

add_executable(bench_radiation bench_radiation.cpp)
target_link_libraries(bench_radiation PRIVATE sailforce::radiation benchmark::benchmark)

add_executable(bench_steering bench_steering.cpp)
target_link_libraries(bench_steering PRIVATE sailforce::steering benchmark::benchmark)

# The gridded-map PRP: per-evaluation cost at each resolution, with the spherical optical model
# as the baseline, and the accuracy-against-cost table (gridded_accuracy; docs in its header).
add_executable(bench_gridded bench_gridded.cpp)
target_link_libraries(bench_gridded PRIVATE sailforce::earth sailforce::radiation benchmark::benchmark)
target_compile_definitions(bench_gridded PRIVATE SAILFORCE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_executable(gridded_accuracy gridded_accuracy.cpp)
target_link_libraries(gridded_accuracy PRIVATE sailforce::earth sailforce::radiation)
target_compile_definitions(gridded_accuracy PRIVATE SAILFORCE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# Gravity field (20x20 … 180x180) and third-body terms: per-evaluation cost.
add_executable(bench_forces bench_forces.cpp)
target_link_libraries(bench_forces PRIVATE sailforce::geopotential sailforce::astro benchmark::benchmark)
target_compile_definitions(bench_forces PRIVATE SAILFORCE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# The whole right-hand side of the default job through the plugin host, its parts, and a bare
# Odeint dopri5 two-body run of the same span and tolerance (the floor; scripts/bench.sh ratio).
add_executable(bench_rhs bench_rhs.cpp)
target_link_libraries(bench_rhs PRIVATE sailforce::sailforce benchmark::benchmark)
target_compile_definitions(bench_rhs PRIVATE SAILFORCE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# The C++ counterpart of sailforce.evaluate per state (bench/python_evaluate.py --cxx-bench-model).
add_executable(bench_evaluate bench_evaluate.cpp)
target_link_libraries(bench_evaluate PRIVATE sailforce::sailforce benchmark::benchmark)
