# The shipped steering laws (plugins/attitude_laws): the table file's reader directly, the laws
# through the plugin.
sailforce_add_gtest(test_attitude_table SOURCES test_attitude_table.cpp LIBS sailforce::sailforce attitude_table)
target_compile_definitions(test_attitude_table PRIVATE SAILFORCE_ATTITUDE_LAWS_PLUGIN="$<TARGET_FILE:attitude_laws>")
add_dependencies(test_attitude_table attitude_laws)
