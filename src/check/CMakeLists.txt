# kerf check: the independent verifier. It may use formats/ and geometry/ only, never
# src/planner or src/timing, so that a planner bug cannot hide itself.
kerf_library(kerf_check
  SOURCES check.cpp motion_check.cpp reverse_check.cpp part_check.cpp coverage_check.cpp limits_check.cpp
          material.cpp kerf_line.cpp segment_grid.cpp plan_unreachable.cpp
  PUBLIC_DEPS kerf_format_trajectory kerf_geometry
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
