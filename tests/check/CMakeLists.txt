# kerf check tests: the trajectory format, the kerf offset, the checker, and the command.
kerf_test(kerf_trajectory_format_test SOURCES trajectory_format_test.cpp DEPS kerf_format_trajectory)
kerf_test(kerf_offset_test SOURCES offset_test.cpp DEPS kerf_geometry)
kerf_test(kerf_check_test SOURCES check_test.cpp DEPS kerf_check)
# The checker's own kerf offset, and a wrong offset refused.
kerf_test(kerf_kerf_line_test SOURCES kerf_line_test.cpp DEPS kerf_check)
kerf_test(kerf_check_cli_test SOURCES check_cli_test.cpp DEPS kerf_check nlohmann_json::nlohmann_json)
target_compile_definitions(kerf_check_cli_test PRIVATE KERF_EXE="$<TARGET_FILE:kerf>")
add_dependencies(kerf_check_cli_test kerf)
