# libFuzzer targets (docs/fuzzing.md), built only with -DKERF_FUZZ=ON in their own build folder
# with clang; ./scripts/fuzz configures, builds and runs them. Every kerf library in that build
# is compiled with -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize=vptr (KERF_SANITIZE).
function(kerf_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  kerf_executable(${name} SOURCES ${name}.cpp ${ARG_SOURCES} DEPS ${ARG_DEPS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

kerf_fuzz_target(fuzz_dxf DEPS kerf_format_dxf)
kerf_fuzz_target(fuzz_svg DEPS kerf_format_svg)
# The mesh target reads its inputs in a child process, as kerf does (fuzz_mesh.cpp);
# child_report.cpp names whose code a child died in, by the source files under this repository.
kerf_fuzz_target(fuzz_mesh SOURCES reader_child.cpp child_report.cpp child_coverage.cpp DEPS kerf_format_mesh_import assimp::assimp)
# Not instrumented: it names the coverage counters' section bounds (child_coverage.hpp).
set_source_files_properties(child_coverage.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=fuzzer-no-link)
target_compile_definitions(fuzz_mesh PRIVATE KERF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
kerf_fuzz_target(fuzz_trajectory DEPS kerf_format_trajectory)
kerf_fuzz_target(fuzz_plan_json DEPS kerf_plan_json_read)
kerf_fuzz_target(fuzz_profile DEPS kerf_format_profile)
kerf_fuzz_target(fuzz_run_log DEPS kerf_format_run_log)
# The two byte parsers are compiled alone: the whole simulator and executor (Ipopt) would
# multiply the fuzz build's time for two small files.
kerf_fuzz_target(fuzz_open_interface SOURCES ${PROJECT_SOURCE_DIR}/src/sim/open_interface.cpp)
kerf_fuzz_target(fuzz_pose_datagram
  SOURCES ${PROJECT_SOURCE_DIR}/src/executor/pose_feed.cpp ${PROJECT_SOURCE_DIR}/src/executor/clock.cpp)
target_include_directories(fuzz_open_interface PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_include_directories(fuzz_pose_datagram PRIVATE ${PROJECT_SOURCE_DIR}/src)
