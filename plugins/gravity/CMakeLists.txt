add_library(gravity_math STATIC gravity.cpp)
target_include_directories(gravity_math PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(gravity_math PUBLIC sailforce::force_api sailforce::geopotential Eigen3::Eigen)

sailforce_add_force_plugin(gravity gravity_plugin.cpp)
target_link_libraries(gravity PRIVATE gravity_math)
