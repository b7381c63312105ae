# Tests of src/executor (kerf-run). ctest names start with Run.
kerf_test(kerf_run_unit_test
  SOURCES open_interface_test.cpp pose_feed_test.cpp reference_test.cpp wheel_commands_test.cpp
          run_profile_test.cpp robot_link_test.cpp
  DEPS kerf_executor)

# A measuring tool for the figures in docs/executor.md (plan vs kerf-sim's truth log).
kerf_executable(kerf_run_figures SOURCES run_figures_main.cpp DEPS kerf_format_trajectory)
target_include_directories(kerf_run_figures PRIVATE ${PROJECT_SOURCE_DIR})

# kerf-run and kerf-sim as real processes.
kerf_test(kerf_run_e2e_test SOURCES run_e2e_test.cpp DEPS kerf_format_trajectory nlohmann_json::nlohmann_json)
target_compile_definitions(kerf_run_e2e_test PRIVATE KERF_RUN_EXE="$<TARGET_FILE:kerf-run>" KERF_SIM_EXE="$<TARGET_FILE:kerf-sim>")
add_dependencies(kerf_run_e2e_test kerf-run kerf-sim)
