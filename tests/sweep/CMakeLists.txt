sailforce_add_gtest(test_sweep SOURCES test_sweep.cpp LIBS sailforce::sailforce nlohmann_json::nlohmann_json)
add_dependencies(test_sweep sailprop)
target_compile_definitions(test_sweep PRIVATE SAILPROP_EXE="$<TARGET_FILE:sailprop>")

# The hardening families of sweeps (injection, names, case ids, locking, failures, foreign log
# lines, validation before writing, double PRP, --jobs, dates, median): tiny sweeps, seconds.
sailforce_add_gtest(test_sweep_hardening SOURCES test_sweep_hardening.cpp
  LIBS sailforce::sailforce nlohmann_json::nlohmann_json)
add_dependencies(test_sweep_hardening sailprop bad_plugins)
target_compile_definitions(test_sweep_hardening PRIVATE SAILPROP_EXE="$<TARGET_FILE:sailprop>"
  SAILFORCE_BAD_PLUGIN_DIR="${SAILFORCE_BAD_PLUGIN_DIR}")

if(SAILFORCE_WITH_MPI)
  # sailprop-mpi against the threaded sweep, and a threaded log completed by sailprop-mpi --resume:
  # the same results apart from run times (scripts/test-mpi.sh runs the same on quick.toml).
  add_test(NAME sweep_mpi_matches_threads
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/compare_mpi.sh" "$<TARGET_FILE:sailprop>" "$<TARGET_FILE:sailprop-mpi>"
            "${CMAKE_CURRENT_SOURCE_DIR}/tiny-mpi.toml" "${CMAKE_CURRENT_BINARY_DIR}/mpi" 3)
  set_tests_properties(sweep_mpi_matches_threads PROPERTIES LABELS "unit;mpi"
    ENVIRONMENT "MPIRUN=${MPIEXEC_EXECUTABLE}" TIMEOUT 300)
endif()

# One start date of the paper's grid against the paper's figures: minutes, so label `long`.
sailforce_add_gtest(test_sweep_paper SOURCES test_sweep_paper.cpp LIBS sailforce::io LABELS long)
add_dependencies(test_sweep_paper sailprop)
target_compile_definitions(test_sweep_paper PRIVATE SAILPROP_EXE="$<TARGET_FILE:sailprop>")

# Study sweeps (force lists per label, altitude axis, differences report) and the Fig. 3 style:
# tiny sweeps, seconds.
sailforce_add_gtest(test_sweep_study SOURCES test_sweep_study.cpp LIBS sailforce::sailforce nlohmann_json::nlohmann_json)
add_dependencies(test_sweep_study sailprop)
target_compile_definitions(test_sweep_study PRIVATE SAILPROP_EXE="$<TARGET_FILE:sailprop>")
