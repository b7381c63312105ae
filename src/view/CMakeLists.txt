# kerf view (docs/report.md, "Viewer"): plan.json, trajectory and run log to one HTML page.
# Reads kerf's own files only (logs through kerf_format_run_log, matched by kerf_diff): no CGAL,
# no planner.
set(KERF_VIEW_PAGE_HTML ${CMAKE_CURRENT_SOURCE_DIR}/page/viewer.html)
set(KERF_VIEW_PAGE_JS ${CMAKE_CURRENT_SOURCE_DIR}/page/viewer.js)
set(KERF_VIEW_PAGE_CSS ${CMAKE_CURRENT_SOURCE_DIR}/page/viewer.css)
set(KERF_VIEW_ASSETS ${CMAKE_CURRENT_BINARY_DIR}/page_assets.cpp)
add_custom_command(
  OUTPUT ${KERF_VIEW_ASSETS}
  COMMAND ${CMAKE_COMMAND} -DOUT=${KERF_VIEW_ASSETS} -DHTML=${KERF_VIEW_PAGE_HTML}
          -DJS=${KERF_VIEW_PAGE_JS} -DCSS=${KERF_VIEW_PAGE_CSS}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake
  DEPENDS ${KERF_VIEW_PAGE_HTML} ${KERF_VIEW_PAGE_JS} ${KERF_VIEW_PAGE_CSS}
          ${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake
  COMMENT "Embedding the viewer page")

kerf_library(kerf_view
  SOURCES view_plan.cpp decimate.cpp run_log.cpp view_data.cpp view_json.cpp view_html.cpp
          ${KERF_VIEW_ASSETS}
  PUBLIC_DEPS kerf_format_trajectory kerf_format_run_log kerf_format_base kerf_format_atomic
              kerf_plan_json_read
  PRIVATE_DEPS kerf_diff nlohmann_json::nlohmann_json)
