# sailforce-maps: converts public Earth radiation maps (CERES SYN1deg climatology, Basilisk CERES
# albedo CSVs) to the shipped map format and inspects map files (share/maps/README.md).
add_executable(sailforce-maps main.cpp)
target_link_libraries(sailforce-maps PRIVATE sailforce::earth CLI11::CLI11)
install(TARGETS sailforce-maps RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
