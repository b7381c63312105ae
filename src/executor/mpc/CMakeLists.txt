# kerf_mpc: the Ipopt MPC controller. No other kerf library.
