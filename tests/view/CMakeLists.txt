# kerf view: the library without a browser, then the pages in headless Chromium.
kerf_test(kerf_view_test SOURCES view_test.cpp
  DEPS kerf_view kerf_format_trajectory nlohmann_json::nlohmann_json)

# Debian's python3 with python3-selenium, chromium and chromium-driver (scripts/deps --test).
# The script itself reports "skipped" (exit 77) when any of them is missing.
find_program(KERF_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT KERF_SYSTEM_PYTHON)
  find_program(KERF_SYSTEM_PYTHON python3)
endif()
if(KERF_SYSTEM_PYTHON)
  add_test(NAME kerf_view_browser_test
           COMMAND ${KERF_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.py
                   --kerf $<TARGET_FILE:kerf> --source ${PROJECT_SOURCE_DIR}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(kerf_view_browser_test PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
else()
  message(WARNING "python3 not found: the kerf view browser test is not registered")
endif()

# The real `kerf view` and `kerf plan --formats html`.
kerf_test(kerf_view_cli_test SOURCES view_cli_test.cpp DEPS)
target_compile_definitions(kerf_view_cli_test PRIVATE KERF_EXE="$<TARGET_FILE:kerf>")
add_dependencies(kerf_view_cli_test kerf)
