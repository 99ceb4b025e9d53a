# The atmosphere and drag math in a library of its own, so the tests can call it directly.
add_library(drag_math STATIC atmosphere.cpp drag.cpp)
target_include_directories(drag_math PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(drag_math PUBLIC sailforce::force_api sailforce::earth Eigen3::Eigen)
set_target_properties(drag_math PROPERTIES POSITION_INDEPENDENT_CODE ON)

sailforce_add_force_plugin(drag drag_plugin.cpp)
target_link_libraries(drag PRIVATE drag_math)
