# Planner library. One SOURCES list: add new planner sources to it.
kerf_library(kerf_planner
  SOURCES
    dubins.cpp
    dubins_turn.cpp
    plan.cpp
    curve.cpp
    edge_index.cpp
    waste_map.cpp
    closure.cpp
    sections.cpp
    primitive_reach.cpp
    connect.cpp
    path_builder.cpp
    coverage.cpp
    loop_cutter.cpp
    c_section.cpp
    i_section.cpp
    s_section.cpp
    chains.cpp
    order.cpp
    loop_planner.cpp
    turn_round.cpp
    pass.cpp
    pilot_cover.cpp
    unreachable.cpp
    validate.cpp
    section_planner.cpp
  PUBLIC_DEPS kerf_geometry
  PRIVATE_DEPS kerf_geometry_cgal CGAL::CGAL)
