kerf_library(kerf_exporters
  SOURCES plan_json.cpp
  PUBLIC_DEPS kerf_planner
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

# S.plan.json read back into plain value types, for kerf report and kerf view. No planner,
# no CGAL: kerf_view links it.
kerf_library(kerf_plan_json_read
  SOURCES plan_json_read.cpp
  PUBLIC_DEPS kerf_format_base
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

# Cairo pages to SVG, PDF and PNG bytes, and text set in the report's look: shared by the
# plan report and the kerf diff plot.
kerf_library(kerf_exporter_cairo
  SOURCES cairo_canvas.cpp cairo_text.cpp cairo_halo.cpp
  PUBLIC_DEPS PkgConfig::CAIRO)

# The plan report (docs/report.md): SVG, PDF and PNG drawn once with Cairo.
kerf_library(kerf_exporter_report
  SOURCES report.cpp report_input.cpp report_draw.cpp report_style.cpp report_page.cpp report_cairo.cpp report_ink.cpp
          report_map.cpp report_labels.cpp report_insets.cpp report_title.cpp report_legend.cpp report_tables.cpp
  PUBLIC_DEPS kerf_exporters kerf_planner kerf_format_trajectory
  PRIVATE_DEPS kerf_exporter_cairo kerf_plan_json_read kerf_format_atomic)

# G-code (docs/gcode.md): RS274/NGC as LinuxCNC reads it, timed by the trajectory.
kerf_library(kerf_exporter_gcode
  SOURCES gcode.cpp
  PUBLIC_DEPS kerf_planner kerf_format_trajectory)

# The kerf diff plot (docs/diff.md): planned against logged paths, SVG, PDF and PNG drawn once
# with Cairo in the plan report's look.
kerf_library(kerf_exporter_diff
  SOURCES diff_plot.cpp diff_chart.cpp
  PUBLIC_DEPS kerf_diff
  PRIVATE_DEPS kerf_exporter_cairo kerf_format_atomic)
