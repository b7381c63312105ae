kerf_test(kerf_dubins_test SOURCES dubins_test.cpp DEPS kerf_planner)

# OMPL is only an oracle for the tests: it never reaches kerf_planner.
if(OMPL_FOUND)
  kerf_test(kerf_dubins_ompl_test SOURCES dubins_ompl_test.cpp DEPS kerf_planner kerf_dep_ompl)
else()
  message(STATUS "kerf: OMPL not found (libompl-dev): kerf_dubins_ompl_test is skipped")
endif()

# Property test: planner output against the independent checker (they share only geometry).
kerf_test(kerf_planner_property_test SOURCES planner_property_test.cpp DEPS kerf_planner kerf_timing kerf_check)

# Every sample: planned as kerf plan plans it (src/pipeline), checked, and compared with its golden summary.
kerf_test(kerf_samples_test SOURCES samples_test.cpp DEPS kerf_pipeline kerf_formats kerf_planner kerf_check kerf_geometry_cgal nlohmann_json::nlohmann_json)

# Sections: independent of flattening density, and the paper's classes on known shapes.
kerf_test(kerf_sections_test SOURCES sections_test.cpp DEPS kerf_planner)

# Coverage: measured on the drawn curve, as the checker measures it.
kerf_test(kerf_coverage_test SOURCES coverage_test.cpp DEPS kerf_planner)

# WasteMap's shortcuts answer as the plain tests they replace.
kerf_test(kerf_waste_map_test SOURCES waste_map_test.cpp DEPS kerf_planner)

# Link words turned away by their end segments only when the path test turns them away.
kerf_test(kerf_primitive_reach_test SOURCES primitive_reach_test.cpp DEPS kerf_planner)

# The WasteMap's edge index answers as the CGAL segment tree it replaces.
kerf_test(kerf_edge_index_test SOURCES edge_index_test.cpp DEPS kerf_planner kerf_geometry_cgal)

# Each section solver on small hand-made curves.
kerf_test(kerf_solvers_test SOURCES solvers_test.cpp DEPS kerf_planner)

# The paper's cardioid drawn 20 ways: complete, the cusp tip reached, travel within 1 %.
kerf_test(kerf_cardioid_test SOURCES cardioid_test.cpp DEPS kerf_planner kerf_timing kerf_check)

# A noisy blob whose first chain's start leads nowhere: the loop is still cut.
kerf_test(kerf_noisy_start_test SOURCES noisy_start_test.cpp DEPS kerf_planner kerf_timing kerf_check)

# The link search with its leg memo answers as without it.
kerf_test(kerf_connect_test SOURCES connect_test.cpp DEPS kerf_planner)

# Unreachable stretches explained side by side are those explained on one thread.
kerf_test(kerf_unreachable_test SOURCES unreachable_test.cpp DEPS kerf_planner)
