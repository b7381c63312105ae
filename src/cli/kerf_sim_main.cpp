// kerf-sim: a simulated iRobot Create carrying a jigsaw, for kerf-run to drive (docs/sim.md).
// Thin: the simulator lives in kerf_sim.
#include <CLI/CLI.hpp>

#include <cmath>
#include <iostream>
#include <random>

#include "cli/exit_status.hpp"
#include "formats/input_error.hpp"
#include "sim/cli_values.hpp"
#include "sim/faults.hpp"
#include "sim/output_file.hpp"
#include "sim/run_loop.hpp"

namespace {

constexpr int kUsage = code(kerf::cli::ExitStatus::Usage);  // docs/sim.md
constexpr int kFailed = code(kerf::cli::ExitStatus::Failed);

std::uint64_t fresh_seed() {
  std::random_device rd;
  return (static_cast<std::uint64_t>(rd()) << 32) ^ rd();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"kerf-sim: a simulated iRobot Create with a jigsaw. It speaks the Open Interface "
               "on a new pseudo-terminal (printed as 'serial /dev/pts/N' on stdout) and sends its "
               "pose as UDP lines 't x y theta quality' (s, mm, mm, rad) to 127.0.0.1.",
               "kerf-sim"};
  app.set_version_flag("--version", std::string("kerf-sim ") + KERF_VERSION);
  kerf::sim::RunOptions o;
  std::string start, seed_text;
  std::vector<std::string> faults;
  std::uint64_t seed = 0;
  app.add_option("--profile", o.profile_path, "simulator profile TOML ([sim] table; docs/sim.md)")
      ->check(CLI::ExistingFile);
  app.add_option("--start", start, "initial pose of the blade point X,Y,THETA (mm, mm, rad); default 0,0,0");
  app.add_option("--link", o.link, "also make this path a symlink to the pseudo-terminal (an old symlink is replaced)");
  app.add_option("--pose-port", o.pose_port, "UDP port on 127.0.0.1 for the pose feed")
      ->check(CLI::Range(1, 65535))->capture_default_str();
  app.add_option("--truth", o.truth_path, "ground-truth CSV, one row per 10 ms (t s, x y mm, theta rad, "
                                          "wheel speeds and commands mm/s, mode)");
  app.add_option("--serial-capture", o.capture_path, "every byte received on the link, raw");
  app.add_option("--fault", faults,
                 "KIND@T[:ARG], T in s of the simulator's clock: pose-stop, pose-jump[:MM] (mm, "
                 "default 50), wheel-stall[:left|right], serial-freeze[:S] (s, default for ever), "
                 "bump[:left|right|both], wheel-drop[:left|right|both]; repeatable");
  app.add_option("--time-scale", o.time_scale, "run the clock K times faster than the wall clock")
      ->capture_default_str();
  auto* seed_opt = app.add_option("--seed", seed, "seed of the pose noise (default: random, logged)");
  try {
    app.parse(argc, argv);
    for (const std::string& f : faults) o.setup.faults.push_back(kerf::sim::parse_fault(f));
    if (!start.empty()) o.setup.start = kerf::sim::parse_start(start);
    if (!(o.time_scale > 0) || !std::isfinite(o.time_scale))
      throw kerf::sim::UsageError("--time-scale must be a number > 0");
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? code(kerf::cli::ExitStatus::Ok) : kUsage;
  } catch (const std::invalid_argument& e) {  // FaultSpecError, UsageError
    std::cerr << "kerf-sim: " << e.what() << "\n";
    return kUsage;
  }
  o.setup.seed = *seed_opt ? seed : fresh_seed();
  try {
    if (!o.profile_path.empty()) o.setup.profile = kerf::sim::read_sim_profile(o.profile_path);
    std::cerr << "kerf-sim: seed " << o.setup.seed << "\n";
    kerf::sim::run_simulator(o, std::cout, std::cerr);
  } catch (const kerf::formats::InputError& e) {
    std::cerr << "kerf-sim: " << e.what() << "\n";
    return kFailed;
  } catch (const kerf::sim::OutputError& e) {
    std::cerr << "kerf-sim: " << e.what() << "\n";
    return kFailed;
  }
  return code(kerf::cli::ExitStatus::Ok);
}
