add_library(srp_optical_math STATIC srp_optical.cpp)
target_include_directories(srp_optical_math PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(srp_optical_math PUBLIC sailforce::radiation)

sailforce_add_force_plugin(srp_optical srp_optical_plugin.cpp)
target_link_libraries(srp_optical PRIVATE srp_optical_math)
