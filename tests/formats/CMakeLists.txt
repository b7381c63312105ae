kerf_test(kerf_dxf_test SOURCES dxf_reader_test.cpp dxf_bad_input_test.cpp dxf_split_test.cpp DEPS kerf_format_dxf)
kerf_test(kerf_svg_test SOURCES svg_reader_test.cpp DEPS kerf_format_svg)
kerf_test(kerf_mesh_test SOURCES mesh_reader_test.cpp mesh_isolation_test.cpp DEPS kerf_format_mesh)
kerf_test(kerf_formats_test SOURCES cross_format_test.cpp DEPS kerf_formats)
kerf_test(kerf_loop_repair_test SOURCES loop_repair_test.cpp DEPS kerf_formats)

# Fit-point splines against ezdxf's fit_points_to_cad_cv (python3-ezdxf, Debian's python3).
find_program(KERF_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT KERF_SYSTEM_PYTHON)
  find_program(KERF_SYSTEM_PYTHON python3)
endif()
kerf_test(kerf_fit_spline_test SOURCES fit_spline_test.cpp
  DEPS kerf_formats kerf_geometry_cgal nlohmann_json::nlohmann_json)
target_compile_definitions(kerf_fit_spline_test PRIVATE KERF_PYTHON="${KERF_SYSTEM_PYTHON}")
kerf_test(kerf_region_read_test SOURCES region_read_test.cpp DEPS kerf_formats)

# The filled region's area against shapely's unary_union (python3-shapely, scripts/deps --test);
# exit 77 (skipped) without it.
if(KERF_SYSTEM_PYTHON)
  add_test(NAME kerf_region_area_oracle
           COMMAND ${KERF_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/region_area_oracle.py
                   $<TARGET_FILE:kerf> ${PROJECT_BINARY_DIR}/region_area_oracle
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(kerf_region_area_oracle PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
kerf_test(kerf_isolated_call_test SOURCES isolated_call_test.cpp DEPS kerf_format_base)
kerf_test(kerf_limits_test SOURCES limits_test.cpp DEPS kerf_formats)
