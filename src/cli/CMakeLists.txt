# The heap setup, apart so the bench can time a read as kerf plan does it.
kerf_library(kerf_process_heap SOURCES process_heap.cpp)

kerf_library(kerf_cli
  SOURCES read_options.cpp info_command.cpp plan_command.cpp plan_summary.cpp check_command.cpp report_command.cpp
          view_command.cpp diff_command.cpp memory_limit.cpp memory_option.cpp
  PUBLIC_DEPS kerf_formats CLI11::CLI11 kerf_check
  PRIVATE_DEPS nlohmann_json::nlohmann_json kerf_pipeline kerf_planner kerf_timing kerf_exporters kerf_format_profile
               kerf_format_atomic kerf_exporter_report kerf_exporter_gcode kerf_view
               kerf_diff kerf_exporter_diff kerf_plan_json_read kerf_process_heap)

kerf_executable(kerf SOURCES kerf_main.cpp DEPS kerf_cli)
kerf_executable(kerf-sim SOURCES kerf_sim_main.cpp DEPS kerf_sim CLI11::CLI11)
kerf_executable(kerf-run SOURCES kerf_run_main.cpp DEPS kerf_executor CLI11::CLI11)
