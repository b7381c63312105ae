# Tests of src/sim: the parts stepped by hand, then the real kerf-sim program on loopback.
kerf_test(kerf_sim_test
  SOURCES open_interface_test.cpp motor_test.cpp faults_profile_test.cpp simulator_test.cpp signal_watch_test.cpp
  DEPS kerf_sim kerf_format_base)

# The real program, started by the tests on loopback.
kerf_test(kerf_sim_process_test
  SOURCES sim_process_test.cpp
  DEPS kerf_sim)
target_compile_definitions(kerf_sim_process_test PRIVATE KERF_SIM_EXE="$<TARGET_FILE:kerf-sim>")
add_dependencies(kerf_sim_process_test kerf-sim)
