sailforce_add_gtest(test_sweep SOURCES test_sweep.cpp LIBS sailforce::sailforce nlohmann_json::nlohmann_json)
add_dependencies(test_sweep sailprop)
target_compile_definitions(test_sweep PRIVATE SAILPROP_EXE="$<TARGET_FILE:sailprop>")
