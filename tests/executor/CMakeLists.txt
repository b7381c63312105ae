# Tests of src/executor.
