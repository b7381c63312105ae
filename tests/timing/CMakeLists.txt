# The time law, the robot profile, and every sample's rows against the limits.
kerf_test(kerf_timing_test SOURCES timing_test.cpp
  DEPS kerf_timing kerf_formats kerf_format_profile kerf_format_trajectory)

# The trajectory writer's decimals against std::to_chars.
kerf_test(kerf_trajectory_writer_test SOURCES trajectory_writer_test.cpp DEPS kerf_format_trajectory)
