add_library(third_body_math STATIC third_body.cpp)
target_include_directories(third_body_math PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(third_body_math PUBLIC sailforce::force_api)

sailforce_add_force_plugin(third_body third_body_plugin.cpp)
target_link_libraries(third_body PRIVATE third_body_math sailforce::astro)
