add_subdirectory(gravity)
