# tests for core/earth
sailforce_add_gtest(test_earth_cap_averages SOURCES test_cap_averages.cpp LIBS sailforce::earth)
sailforce_add_gtest(test_earth_flux SOURCES test_flux.cpp LIBS sailforce::earth)
sailforce_add_gtest(test_earth_maps SOURCES test_maps.cpp LIBS sailforce::earth ZLIB::ZLIB)
sailforce_add_gtest(test_earth_shipped_maps SOURCES test_shipped_maps.cpp LIBS sailforce::earth)
sailforce_add_gtest(test_earth_zonal_fit SOURCES test_zonal_fit.cpp LIBS sailforce::earth)
