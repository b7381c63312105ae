# kerf_diff: planned against logged paths (docs/diff.md): matching, figures, output; the logs
# are read by kerf_format_run_log. No CGAL and no planner: it reads kerf's own text formats only.
kerf_library(kerf_diff
  SOURCES match.cpp circle_fit.cpp figures.cpp output.cpp
  PUBLIC_DEPS kerf_format_run_log kerf_format_trajectory kerf_format_base
  PRIVATE_DEPS nlohmann_json::nlohmann_json Eigen3::Eigen)
