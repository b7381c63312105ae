# Tests of src/diff.
