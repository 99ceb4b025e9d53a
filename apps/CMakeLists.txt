add_subdirectory(sailprop)
