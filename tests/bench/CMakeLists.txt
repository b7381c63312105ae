# Google Benchmark programs, run by ./scripts/bench. One executable: add benchmark files
# to KERF_BENCH_SOURCES.
set(KERF_BENCH_SOURCES
  dubins_bench.cpp
  planner_bench.cpp
  region_bench.cpp)

# Drawings of five kinds at any size (shapes.hpp), for the planner and reader benchmarks.
kerf_library(kerf_bench_shapes SOURCES shapes.cpp shape_files.cpp
  PUBLIC_DEPS kerf_geometry PRIVATE_DEPS PkgConfig::CAIRO)
# One measurement per process (peak memory of that drawing alone): driven by scale.py.
kerf_executable(kerf_scale SOURCES scale_main.cpp DEPS kerf_bench_shapes kerf_planner kerf_formats kerf_process_heap)

add_executable(kerf_bench ${KERF_BENCH_SOURCES})
kerf_apply_flags(kerf_bench)
target_link_libraries(kerf_bench PRIVATE kerf_planner benchmark::benchmark)

# kerf-run's MPC solve times (N = 10, 20, 40).
if(TARGET kerf_mpc)
  target_sources(kerf_bench PRIVATE mpc_bench.cpp)
  target_link_libraries(kerf_bench PRIVATE kerf_mpc)
endif()
# kerf diff on a long log.
if(TARGET kerf_diff)
  target_sources(kerf_bench PRIVATE diff_bench.cpp)
  target_link_libraries(kerf_bench PRIVATE kerf_diff)
endif()

# OMPL is the reference to compare with; the benchmarks of our own code run without it.
if(OMPL_FOUND)
  target_link_libraries(kerf_bench PRIVATE kerf_dep_ompl)
  target_compile_definitions(kerf_bench PRIVATE KERF_HAVE_OMPL=1)
else()
  message(STATUS "kerf: OMPL not found: kerf_bench runs without the OMPL reference")
endif()
# kerf view: the page for a 10^5-row trajectory (size and build time).
if(TARGET kerf_view)
  target_sources(kerf_bench PRIVATE view_bench.cpp)
  target_link_libraries(kerf_bench PRIVATE kerf_view)
endif()
