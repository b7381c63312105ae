# Helpers that give every kerf target the same flags, so no block is copied.
include_guard(GLOBAL)

# Flags for kerf's own code (never for third-party code).
function(kerf_apply_flags target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion)
  if(KERF_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(KERF_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=${KERF_SANITIZE} -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=${KERF_SANITIZE})
  endif()
endfunction()

# kerf_library(NAME SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# A static library whose public headers are found as "geometry/...", "formats/...".
function(kerf_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  kerf_apply_flags(${name})
endfunction()

# kerf_executable(NAME SOURCES ... [DEPS ...])
function(kerf_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  kerf_apply_flags(${name})
endfunction()

# kerf_test(NAME SOURCES ... [DEPS ...]): a GoogleTest program registered with ctest.
# Tests run from the source tree so they find samples/ and tests/data/.
function(kerf_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  # Tests share helpers as "tests/support/...".
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    KERF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    KERF_BINARY_DIR="${PROJECT_BINARY_DIR}")
  kerf_apply_flags(${name})
  # The planner's, the geometry's and the checker's tests carry the label "invariants": CI's
  # Debug leg (scripts/test) builds target kerf_invariant_tests and runs them with the
  # invariant checks on.
  set(properties "")
  if(CMAKE_CURRENT_SOURCE_DIR MATCHES "/tests/(planner|geometry|check)$")
    set(properties PROPERTIES LABELS invariants)
    add_dependencies(kerf_invariant_tests ${name})
  endif()
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       DISCOVERY_TIMEOUT 60 ${properties})
endfunction()
