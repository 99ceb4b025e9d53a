# The shipped steering laws (plugins/attitude_laws): the table file's reader directly, the laws
# through the plugin.
sailforce_add_gtest(test_attitude_table SOURCES test_attitude_table.cpp LIBS sailforce::sailforce attitude_table)
target_compile_definitions(test_attitude_table PRIVATE SAILFORCE_ATTITUDE_LAWS_PLUGIN="$<TARGET_FILE:attitude_laws>")
add_dependencies(test_attitude_table attitude_laws)
# The normal-only path of every shipped law against the full body frame.
sailforce_add_gtest(test_sail_normal SOURCES test_sail_normal.cpp LIBS sailforce::sailforce)
target_compile_definitions(test_sail_normal PRIVATE SAILFORCE_ATTITUDE_LAWS_PLUGIN="$<TARGET_FILE:attitude_laws>")
add_dependencies(test_sail_normal attitude_laws)
