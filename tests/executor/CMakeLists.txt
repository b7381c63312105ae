# Tests of src/executor (kerf-run). ctest names start with Run.
kerf_test(kerf_run_unit_test
  SOURCES open_interface_test.cpp pose_feed_test.cpp
  DEPS kerf_executor)
