# The robot's executor: kerf-run's library (serial link, pose feed, reference, loop, log).
# It links kerf's text formats, Eigen and Ipopt (through kerf_mpc) and nothing geometric.
add_subdirectory(mpc)

kerf_library(kerf_executor
  SOURCES clock.cpp serial_port.cpp open_interface.cpp robot_link.cpp pose_feed.cpp
          reference.cpp progress_clock.cpp motion_estimate.cpp wheel_reversal.cpp wheel_commands.cpp
          wheel_observer.cpp run_log.cpp run_profile.cpp watchdog.cpp
          status_line.cpp sim_child.cpp controller.cpp executor.cpp run_program.cpp
  PUBLIC_DEPS kerf_mpc kerf_format_trajectory kerf_format_profile kerf_format_run_log kerf_format_base
  PRIVATE_DEPS PkgConfig::TOMLPP)
