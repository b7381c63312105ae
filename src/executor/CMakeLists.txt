# The robot's executor: kerf-run's library (serial link, pose feed, reference, loop, log).
add_subdirectory(mpc)
