# The table law's file reader in a library of its own, so the tests can call it directly.
add_library(attitude_table STATIC attitude_table.cpp)
target_include_directories(attitude_table PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(attitude_table PUBLIC sailforce::force_api Eigen3::Eigen PRIVATE sailforce::io sailforce::astro)
set_target_properties(attitude_table PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The shipped steering laws (libsailforce_force_attitude_laws.so): attitude laws only, no models.
sailforce_add_force_plugin(attitude_laws attitude_laws_plugin.cpp)
target_link_libraries(attitude_laws PRIVATE attitude_table sailforce::steering sailforce::radiation)
