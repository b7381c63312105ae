kerf_test(kerf_geometry_test
  SOURCES flatten_test.cpp chain_test.cpp outline_test.cpp region_test.cpp
  DEPS kerf_geometry)

# The CGAL boundary: find_crossing against the exact sweep over every edge (the reference
# needs CGAL itself), winding_boundary's fast path against its exact arrangement, find_contacts'
# first pass against every pair of edges, merge_overlaps by the area of overlapping grid rectangles.
kerf_test(kerf_geometry_cgal_test
  SOURCES crossings_test.cpp winding_test.cpp contacts_test.cpp overlaps_test.cpp
  DEPS kerf_geometry_cgal CGAL::CGAL)
