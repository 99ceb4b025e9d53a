# sailforce::io: hostile-input-safe file and process helpers (POSIX). The lowest layer: it links
# nothing of sailforce, so the map readers (earth), the host and the apps can all use it.
add_library(sailforce_io STATIC
  src/files.cpp
  src/folders.cpp
  src/names.cpp
  src/process.cpp
  src/text.cpp)
add_library(sailforce::io ALIAS sailforce_io)
target_include_directories(sailforce_io PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>")
set_target_properties(sailforce_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
