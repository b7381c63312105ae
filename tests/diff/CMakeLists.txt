# kerf diff (docs/diff.md): figures on synthetic logs with known answers, the log reader.
kerf_test(kerf_diff_test SOURCES diff_test.cpp log_reader_test.cpp
  DEPS kerf_diff kerf_format_trajectory)
