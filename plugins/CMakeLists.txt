add_subdirectory(gravity)
add_subdirectory(srp_optical)
add_subdirectory(prp_spherical_common)  # before the two plugins that link it
add_subdirectory(prp_spherical_optical)
add_subdirectory(prp_spherical_ideal)
add_subdirectory(prp_gridded)
add_subdirectory(third_body)
add_subdirectory(drag)
add_subdirectory(attitude_laws)
