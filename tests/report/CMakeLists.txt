# The plan report: inputs, the three formats, pixels and text of the rendered pages
# (poppler's pdftoppm and pdftotext), SVG well-formedness (libxml2), and `kerf report`.
kerf_test(kerf_report_test SOURCES report_test.cpp
  DEPS kerf_pipeline kerf_exporter_report kerf_exporters kerf_planner kerf_timing kerf_formats kerf_format_atomic
       nlohmann_json::nlohmann_json)

find_program(KERF_PDFTOPPM pdftoppm)
find_program(KERF_PDFTOTEXT pdftotext)
find_program(KERF_PDFINFO pdfinfo)
if(KERF_PDFTOPPM AND KERF_PDFTOTEXT AND KERF_PDFINFO)
  kerf_test(kerf_report_render_test SOURCES report_render_test.cpp
    DEPS kerf_pipeline kerf_exporter_report kerf_planner kerf_timing kerf_formats kerf_format_atomic
         LibXml2::LibXml2 PkgConfig::CAIRO)

  kerf_test(kerf_report_cli_test SOURCES report_cli_test.cpp
    DEPS kerf_pipeline kerf_exporter_report kerf_exporters kerf_planner kerf_timing kerf_formats kerf_format_atomic)
  target_compile_definitions(kerf_report_cli_test PRIVATE KERF_EXE="$<TARGET_FILE:kerf>")
  add_dependencies(kerf_report_cli_test kerf)
else()
  message(WARNING "poppler-utils (pdftoppm, pdftotext, pdfinfo) not found: report render tests skipped")
endif()

# Labels and order numbers never overlap, and the legend fits (from the drawing's own records).
kerf_test(kerf_report_crowding_test SOURCES report_crowding_test.cpp
  DEPS kerf_pipeline kerf_exporter_report kerf_exporters kerf_planner kerf_timing kerf_formats kerf_format_atomic)

# A view of part of the drawing skips what lies off it, and looks the same pixel for pixel.
kerf_test(kerf_report_cull_test SOURCES report_cull_test.cpp
  DEPS kerf_pipeline kerf_exporter_report kerf_exporters kerf_planner kerf_timing kerf_formats kerf_format_atomic
       PkgConfig::CAIRO)

# S.plan.json, streamed, against the one nlohmann tree it used to be built as.
kerf_test(kerf_plan_json_test SOURCES plan_json_test.cpp
  DEPS kerf_exporters kerf_planner kerf_timing kerf_formats kerf_format_profile nlohmann_json::nlohmann_json)

# Marks closer than a gap share one: the cells give the groups of trying every group.
kerf_test(kerf_report_cluster_test SOURCES report_cluster_test.cpp DEPS kerf_exporter_report PkgConfig::CAIRO)

# Table cells break where measuring every candidate line whole breaks them.
kerf_test(kerf_report_wrap_test SOURCES report_wrap_test.cpp DEPS kerf_exporter_report kerf_exporter_cairo PkgConfig::CAIRO)
