# Tests of src/mpc.
