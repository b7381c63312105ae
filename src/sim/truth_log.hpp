// The simulator's ground truth as CSV (docs/executor.md, kerf-sim): `#` comment lines (the
// profile, the seed, the start pose, the faults), the header
// `t,x,y,theta,ul,ur,ul_cmd,ur_cmd,mode`, then one row per call of row().
// Does NOT decide when to write rows or when to flush (the run loop does).
#pragma once

#include <string>
#include <vector>

#include "sim/output_file.hpp"
#include "sim/robot.hpp"

namespace kerf::sim {

inline constexpr const char* kTruthHeader = "t,x,y,theta,ul,ur,ul_cmd,ur_cmd,mode";

// One truth row as text (no newline): t 6 decimals, x y 4, theta 6, wheel speeds 3.
std::string truth_row(double t, const Robot& robot);

// Usage: TruthLog log(path, comment lines) writes the comments and the header at once
// (throws OutputError); then row() per period and flush() now and then.
class TruthLog {
 public:
  TruthLog(const std::string& path, const std::vector<std::string>& comments);
  void row(double t, const Robot& robot);
  void flush() { file_.flush(); }

 private:
  OutputFile file_;
};

}  // namespace kerf::sim
