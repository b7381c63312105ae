kerf_library(kerf_exporters
  SOURCES plan_json.cpp
  PUBLIC_DEPS kerf_planner
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

# The plan report (docs/report.md): SVG, PDF and PNG drawn once with Cairo.
kerf_library(kerf_exporter_report
  SOURCES report.cpp report_input.cpp report_draw.cpp
  PUBLIC_DEPS kerf_exporters kerf_planner kerf_format_trajectory
  PRIVATE_DEPS PkgConfig::CAIRO nlohmann_json::nlohmann_json kerf_format_atomic)

# G-code (docs/gcode.md): RS274/NGC as LinuxCNC reads it, timed by the trajectory.
kerf_library(kerf_exporter_gcode
  SOURCES gcode.cpp
  PUBLIC_DEPS kerf_planner kerf_format_trajectory)

# The kerf diff plot (docs/diff.md): planned against logged paths, SVG, PDF and PNG drawn once
# with Cairo in the plan report's look.
kerf_library(kerf_exporter_diff
  SOURCES diff_plot.cpp diff_chart.cpp
  PUBLIC_DEPS kerf_diff
  PRIVATE_DEPS PkgConfig::CAIRO kerf_format_atomic)
