# kerf_sim: the simulated robot behind kerf-sim (docs/sim.md). It shares no code with
# src/executor: it reads the Open Interface from the protocol itself.
kerf_library(kerf_sim
  SOURCES sim_profile.cpp open_interface.cpp sensor_packets.cpp motor.cpp robot.cpp
          faults.cpp pose_feed.cpp rate_log.cpp output_file.cpp truth_log.cpp simulator.cpp
          pty.cpp udp_sender.cpp signal_watch.cpp run_loop.cpp cli_values.cpp
  PUBLIC_DEPS kerf_format_profile kerf_format_base
  PRIVATE_DEPS PkgConfig::TOMLPP)
