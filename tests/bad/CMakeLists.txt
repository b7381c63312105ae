# Every file here is a bad input with its expected message (tests/bad/README.md).
kerf_test(kerf_bad_inputs_test SOURCES bad_inputs_test.cpp DEPS)
target_compile_definitions(kerf_bad_inputs_test PRIVATE KERF_EXE="$<TARGET_FILE:kerf>")
add_dependencies(kerf_bad_inputs_test kerf)

# SIGKILL at random moments: old files intact or new ones complete.
kerf_test(kerf_kill_test SOURCES kill_test.cpp DEPS kerf_format_atomic)
target_compile_definitions(kerf_kill_test PRIVATE KERF_EXE="$<TARGET_FILE:kerf>")
add_dependencies(kerf_kill_test kerf)

# What kerf writes, kerf reads: every sample and the edge cases through check, report, view.
kerf_test(kerf_roundtrip_test SOURCES roundtrip_test.cpp DEPS)
target_compile_definitions(kerf_roundtrip_test PRIVATE KERF_EXE="$<TARGET_FILE:kerf>")
add_dependencies(kerf_roundtrip_test kerf)

# The mutation test, a small seeded sample (tests/bad/mutate.py runs thousands by hand).
add_test(NAME kerf_mutation_smoke
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/mutate.py --kerf $<TARGET_FILE:kerf> --seed 1 --per-file 6
                 --findings ${PROJECT_BINARY_DIR}/mutation-findings
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# What a killed writer leaves behind is removed by the next write into the folder.
kerf_test(kerf_atomic_file_test SOURCES atomic_file_test.cpp DEPS kerf_format_atomic)
