# What only the two spherical PRP plugins share (prp.spherical.optical, prp.spherical.ideal): the
# [[forces]] keys of the planetary flux and the settings parser, so the two never disagree on a
# key. A plugin-side library (it is no part of sailforce::earth, whose math it calls).
add_library(prp_spherical_common STATIC prp_spherical_settings.cpp flux_config.cpp)
target_include_directories(prp_spherical_common PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(prp_spherical_common PUBLIC sailforce::force_api sailforce::earth sailforce::radiation)
set_target_properties(prp_spherical_common PROPERTIES POSITION_INDEPENDENT_CODE ON)
