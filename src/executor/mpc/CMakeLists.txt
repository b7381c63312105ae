# kerf_mpc: the Ipopt MPC controller. No other kerf library.
kerf_library(kerf_mpc
  SOURCES condensed_cost.cpp ipopt_options.cpp mpc.cpp mpc_tnlp.cpp
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS PkgConfig::IPOPT)
