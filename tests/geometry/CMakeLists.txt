kerf_test(kerf_geometry_test
  SOURCES flatten_test.cpp chain_test.cpp outline_test.cpp region_test.cpp
  DEPS kerf_geometry)

# find_crossing against the exact sweep over every edge (the reference needs CGAL itself).
kerf_test(kerf_crossings_test
  SOURCES crossings_test.cpp
  DEPS kerf_geometry_cgal CGAL::CGAL)
