add_subdirectory(sailprop)
add_subdirectory(sailforce-maps)
# The MPI sweep runner is optional: the default build needs no MPI (docs/mpi.md).
if(SAILFORCE_WITH_MPI)
  # The C API only: the MPI-2 C++ bindings are deprecated (and gone from MPI 3).
  set(MPI_CXX_SKIP_MPICXX ON)
  find_package(MPI REQUIRED COMPONENTS CXX)
  add_subdirectory(sailprop-mpi)
endif()
