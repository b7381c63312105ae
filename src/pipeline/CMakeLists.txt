# One drawing read, planned, timed and exported in memory: what kerf plan and the tests share.
kerf_library(kerf_pipeline
  SOURCES concurrent.cpp pipeline.cpp
  PUBLIC_DEPS kerf_formats kerf_format_profile kerf_format_trajectory kerf_planner kerf_timing kerf_exporters
              kerf_exporter_report kerf_exporter_gcode
  PRIVATE_DEPS kerf_format_atomic kerf_view)
