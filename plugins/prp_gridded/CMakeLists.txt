sailforce_add_force_plugin(prp_gridded prp_gridded_plugin.cpp)
target_link_libraries(prp_gridded PRIVATE sailforce::earth sailforce::radiation)
