# kerf_sim: the simulated robot behind kerf-sim.
