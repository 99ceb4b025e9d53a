# sailprop-mpi: the sweep engine of core/host (sweep.hpp) driven across MPI ranks.
add_executable(sailprop-mpi main.cpp coordinator.cpp worker.cpp)
target_link_libraries(sailprop-mpi PRIVATE sailforce::sailforce MPI::MPI_CXX CLI11::CLI11
                                           nlohmann_json::nlohmann_json Threads::Threads)
# Like sailprop it finds the built plugins at ../lib/sailforce/plugins-<abi>; sailprop depends on
# every in-tree plugin, and scripts/test-mpi.sh compares the two.
add_dependencies(sailprop-mpi sailprop)
install(TARGETS sailprop-mpi RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
