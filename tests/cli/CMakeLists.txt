# The real `kerf` binary, run as a process.
kerf_test(kerf_cli_test SOURCES cli_test.cpp DEPS nlohmann_json::nlohmann_json)
target_compile_definitions(kerf_cli_test PRIVATE KERF_EXE="$<TARGET_FILE:kerf>")
add_dependencies(kerf_cli_test kerf)

kerf_test(kerf_loop_rules_cli_test SOURCES loop_rules_cli_test.cpp DEPS)
target_compile_definitions(kerf_loop_rules_cli_test PRIVATE KERF_EXE="$<TARGET_FILE:kerf>")
add_dependencies(kerf_loop_rules_cli_test kerf)

# --max-memory on every command that reads user files; the points limit under kerf info.
kerf_test(kerf_memory_cli_test SOURCES memory_cli_test.cpp DEPS)
target_compile_definitions(kerf_memory_cli_test PRIVATE KERF_EXE="$<TARGET_FILE:kerf>")
add_dependencies(kerf_memory_cli_test kerf)
