# CGAL stays in its own target, linked PRIVATE; none of its headers reach a public header.
kerf_library(kerf_geometry_cgal
  SOURCES cgal/crossings.cpp cgal/segment_tree.cpp cgal/polygon_union.cpp cgal/winding.cpp cgal/winding_nested.cpp cgal/contacts.cpp cgal/overlaps.cpp
  PRIVATE_DEPS CGAL::CGAL)

kerf_library(kerf_geometry
  SOURCES ring.cpp flatten.cpp point_budget.cpp chain.cpp outline.cpp offset.cpp validate.cpp region.cpp fit_spline.cpp
  PRIVATE_DEPS kerf_geometry_cgal Boost::boost Eigen3::Eigen)

# Invariant checks (geometry/invariant.hpp) are on in Debug builds; this turns them on in any.
option(KERF_INVARIANTS "check kerf's internal invariants (KERF_ASSERT) in every build type" OFF)
if(KERF_INVARIANTS)
  target_compile_definitions(kerf_geometry PUBLIC KERF_INVARIANTS)
endif()
