# One target per reader, so each third-party parser stays PRIVATE to its own code.
# The error type and file digests: no geometry, so kerf-run, kerf-sim and kerf diff link
# kerf's own formats without CGAL.
kerf_library(kerf_format_base
  SOURCES input_error.cpp digest.cpp isolated_call.cpp size_limit.cpp read_file.cpp
  PRIVATE_DEPS OpenSSL::Crypto)

kerf_library(kerf_format_common
  SOURCES drawing.cpp
  PUBLIC_DEPS kerf_format_base kerf_geometry)

# The DXF reader: the entry (dxf_reader.cpp) and its parts under dxf/, one job a file.
kerf_library(kerf_format_dxf
  SOURCES dxf_reader.cpp dxf/values.cpp dxf/records.cpp dxf/scanner.cpp dxf/collector.cpp dxf/handed.cpp
          dxf/units.cpp dxf/builder.cpp dxf/curves.cpp dxf/polylines.cpp dxf/splines.cpp
          dxf/blocks.cpp dxf/warnings.cpp
  PUBLIC_DEPS kerf_format_common
  PRIVATE_DEPS PkgConfig::DXFLIB)

# The SVG reader: the entry (svg_reader.cpp) and its parts under svg/, one job a file. svg++'s
# templates are instantiated in svg/traversal.cpp alone.
kerf_library(kerf_format_svg
  SOURCES svg_reader.cpp svg/text.cpp svg/element.cpp svg/viewport.cpp svg/document.cpp
          svg/node.cpp svg/emit.cpp svg/traversal.cpp
  PUBLIC_DEPS kerf_format_common
  PRIVATE_DEPS kerf_dep_svgpp)

# assimp to a triangle soup, run in a child process (isolated_call): no geometry, so the
# mesh fuzz target builds without CGAL.
kerf_library(kerf_format_mesh_import
  SOURCES mesh_import.cpp mesh_wire.cpp mesh_precheck.cpp
  PUBLIC_DEPS kerf_format_base
  PRIVATE_DEPS assimp::assimp)

kerf_library(kerf_format_mesh
  SOURCES mesh_reader.cpp
  PUBLIC_DEPS kerf_format_common kerf_format_mesh_import
  PRIVATE_DEPS kerf_geometry_cgal)

kerf_library(kerf_formats
  SOURCES read_drawing.cpp
  PUBLIC_DEPS kerf_format_dxf kerf_format_svg kerf_format_mesh)

# The trajectory file (docs/formats.md): written by the planner, read by kerf check.
kerf_library(kerf_format_trajectory
  SOURCES trajectory.cpp
  PUBLIC_DEPS kerf_format_base kerf_format_atomic
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

# Tool profiles (TOML).
kerf_library(kerf_format_profile
  SOURCES profile.cpp
  PUBLIC_DEPS kerf_format_base
  PRIVATE_DEPS PkgConfig::TOMLPP)

kerf_library(kerf_format_atomic
  SOURCES atomic_file.cpp)

# kerf-run's run log and kerf-sim's truth log (docs/executor.md): the status words and the
# reader. No geometry, so kerf-run, kerf diff and kerf view share it without CGAL.
kerf_library(kerf_format_run_log
  SOURCES run_log.cpp
  PUBLIC_DEPS kerf_format_base)
