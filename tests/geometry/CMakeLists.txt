kerf_test(kerf_geometry_test
  SOURCES flatten_test.cpp chain_test.cpp outline_test.cpp region_test.cpp
  DEPS kerf_geometry)
