add_subdirectory(sailprop)
add_subdirectory(sailforce-maps)
