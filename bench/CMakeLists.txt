# Google Benchmark targets (built with -DSAILFORCE_BUILD_BENCHMARKS=ON). No timing assertions in
# tests: performance lives here. Run e.g.
#   bench_radiation --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
find_package(benchmark REQUIRED)

# sailforce_add_bench(<name> LIBS <lib>... [PLAIN]): the program <name> from <name>.cpp, linked
# with LIBS and Google Benchmark (PLAIN: a plain program, no Google Benchmark), with
# SAILFORCE_SOURCE_DIR defined so it finds the shipped data in share/.
function(sailforce_add_bench name)
  cmake_parse_arguments(B "PLAIN" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${B_LIBS})
  if(NOT B_PLAIN)
    target_link_libraries(${name} PRIVATE benchmark::benchmark)
  endif()
  target_compile_definitions(${name} PRIVATE SAILFORCE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endfunction()

sailforce_add_bench(bench_radiation LIBS sailforce::radiation)
sailforce_add_bench(bench_steering LIBS sailforce::steering)
# The gridded-map PRP: per-evaluation cost at each resolution, with the spherical optical model
# as the baseline, and the accuracy-against-cost table (gridded_accuracy; docs in its header).
sailforce_add_bench(bench_gridded LIBS sailforce::earth sailforce::radiation)
sailforce_add_bench(gridded_accuracy LIBS sailforce::earth sailforce::radiation PLAIN)
sailforce_add_bench(gridded_uniform LIBS sailforce::earth sailforce::radiation PLAIN)
# Gravity field (20x20 … 180x180) and third-body terms: per-evaluation cost.
sailforce_add_bench(bench_forces LIBS sailforce::geopotential sailforce::astro)
# The whole right-hand side of the default job through the plugin host, its parts, and a bare
# Odeint dopri5 two-body run of the same span and tolerance (the floor; scripts/bench.sh ratio).
sailforce_add_bench(bench_rhs LIBS sailforce::sailforce)
# The C++ counterpart of sailforce.evaluate per state (bench/python_evaluate.py --cxx-bench-model).
sailforce_add_bench(bench_evaluate LIBS sailforce::sailforce)
