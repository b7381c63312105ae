// MPC solve-time benchmark: written below.
