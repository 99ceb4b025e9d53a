# tests for core/earth
sailforce_add_gtest(test_earth_cap_averages SOURCES test_cap_averages.cpp LIBS sailforce::earth)
sailforce_add_gtest(test_earth_flux SOURCES test_flux.cpp LIBS sailforce::earth)
# The Knocke phase's cos/sin (core/earth/src/cos_sin.hpp, a private header) against libm.
sailforce_add_gtest(test_earth_cos_sin SOURCES test_cos_sin.cpp LIBS sailforce::earth)
if(TARGET test_earth_cos_sin)
  target_include_directories(test_earth_cos_sin PRIVATE "${PROJECT_SOURCE_DIR}/core/earth/src")
endif()
sailforce_add_gtest(test_earth_maps SOURCES test_maps.cpp LIBS sailforce::earth ZLIB::ZLIB)
sailforce_add_gtest(test_earth_shipped_maps SOURCES test_shipped_maps.cpp LIBS sailforce::earth)
sailforce_add_gtest(test_earth_zonal_fit SOURCES test_zonal_fit.cpp LIBS sailforce::earth)
# Hostile map and source files: gzip bombs, truncation, FIFOs, devices, failed writes.
sailforce_add_gtest(test_earth_map_input SOURCES test_map_input.cpp LIBS sailforce::earth sailforce::io ZLIB::ZLIB)
# The sailforce-maps tool end to end: non-regular inputs, failed writes keep existing maps.
if(TARGET sailforce-maps)
  sailforce_add_gtest(test_earth_maps_tool SOURCES test_maps_tool.cpp LIBS sailforce::earth)
  target_compile_definitions(test_earth_maps_tool PRIVATE SAILFORCE_MAPS_EXECUTABLE="$<TARGET_FILE:sailforce-maps>")
  add_dependencies(test_earth_maps_tool sailforce-maps)
endif()
