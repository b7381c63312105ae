// The Ipopt options of the MPC, each with the reason for its value (ipopt_options.cpp).
//
// How to use it: set_fixed_options() once before IpoptApplication::Initialize(), then
// set_warm_start_options() before every solve. It does NOT run Ipopt.
#pragma once

#include <IpIpoptApplication.hpp>

namespace kerf::executor::mpc_detail {

// Options that never change. Throws std::logic_error if this Ipopt lacks one of them.
void set_fixed_options(Ipopt::IpoptApplication& app, int max_iterations);

// warm: start from the given multipliers with a small barrier parameter; otherwise a cold
// start. reoptimize: the problem keeps the structure of the previous solve.
void set_warm_start_options(Ipopt::IpoptApplication& app, bool warm, bool reoptimize);

}  // namespace kerf::executor::mpc_detail
