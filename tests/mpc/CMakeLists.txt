# Tests of src/executor/mpc (ctest names start with Mpc).
kerf_test(MpcDerivativesTest SOURCES mpc_derivatives_test.cpp DEPS kerf_mpc)
kerf_test(MpcClosedLoopTest SOURCES mpc_closed_loop_test.cpp DEPS kerf_mpc)
kerf_test(MpcControllerTest SOURCES mpc_controller_test.cpp DEPS kerf_mpc)
