# The pipeline's outputs made side by side (src/pipeline/concurrent.hpp).
kerf_test(kerf_concurrent_test SOURCES concurrent_test.cpp DEPS kerf_pipeline)
kerf_test(kerf_pipeline_outputs_test SOURCES outputs_test.cpp DEPS kerf_pipeline kerf_format_atomic)
