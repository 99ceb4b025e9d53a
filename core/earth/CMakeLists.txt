add_library(sailforce_earth STATIC
  src/maps.cpp
  src/map_file.cpp
  src/insolation.cpp
  src/map_import.cpp
  src/gz_io.cpp
  src/zonal_fit.cpp
  src/knocke.cpp
  src/gridded_setup.cpp
  src/gridded_prp.cpp
  src/gridded_cells.cpp
  src/gridded_cells_line.cpp
  src/geodesy.cpp)
add_library(sailforce::earth ALIAS sailforce_earth)
set_target_properties(sailforce_earth PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(sailforce_earth PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>")
target_link_libraries(sailforce_earth PUBLIC sailforce::radiation sailforce::force_api Eigen3::Eigen PRIVATE ZLIB::ZLIB sailforce::io)
# `#pragma omp simd` in the gridded quadrature's vector passes (no OpenMP runtime is linked).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(sailforce_earth PRIVATE -fopenmp-simd)
endif()
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  # Clang reports each pragma'd loop it leaves scalar (it does so at -O1, the fuzz build).
  target_compile_options(sailforce_earth PRIVATE -Wno-pass-failed)
endif()
# The gridded quadratures' vector loops take square roots and select between branches: GCC
# if-converts and vectorises them only without errno and FP-exception semantics (neither is read
# anywhere; the results are the same IEEE operations).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(src/gridded_prp.cpp src/gridded_cells_line.cpp
                              PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
endif()
