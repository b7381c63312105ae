# kerf diff (docs/diff.md): figures on synthetic logs with known answers, and the log reader
# (formats/run_log.hpp, kerf_format_run_log) on the same synthetic logs.
kerf_test(kerf_diff_test SOURCES diff_test.cpp log_reader_test.cpp
  DEPS kerf_diff kerf_format_run_log kerf_format_trajectory)

# The real `kerf` binary, run as a process.
kerf_test(kerf_diff_cli_test SOURCES diff_cli_test.cpp
  DEPS kerf_format_trajectory nlohmann_json::nlohmann_json)
target_compile_definitions(kerf_diff_cli_test PRIVATE KERF_EXE="$<TARGET_FILE:kerf>")
add_dependencies(kerf_diff_cli_test kerf)

# The plot's pixels and files.
kerf_test(kerf_diff_plot_test SOURCES diff_plot_test.cpp
  DEPS kerf_exporter_diff kerf_diff PkgConfig::CAIRO)

# The logs of a real run: kerf-run driving kerf-sim on loopback.
if(TARGET kerf-run AND TARGET kerf-sim)
  kerf_test(kerf_diff_run_test SOURCES diff_run_test.cpp DEPS nlohmann_json::nlohmann_json)
  target_compile_definitions(kerf_diff_run_test PRIVATE KERF_EXE="$<TARGET_FILE:kerf>"
    KERF_RUN_EXE="$<TARGET_FILE:kerf-run>" KERF_SIM_EXE="$<TARGET_FILE:kerf-sim>")
  add_dependencies(kerf_diff_run_test kerf kerf-run kerf-sim)
endif()
