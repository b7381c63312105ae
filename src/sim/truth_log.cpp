#include "sim/truth_log.hpp"

#include <cstdio>

namespace kerf::sim {

namespace {
constexpr std::size_t kRowBytes = 192;  // a row is under 120 characters
}  // namespace

std::string truth_row(double t, const Robot& r) {
  char line[kRowBytes];
  std::snprintf(line, sizeof line, "%.6f,%.4f,%.4f,%.6f,%.3f,%.3f,%d,%d,%s", t, r.pose().x,
                r.pose().y, r.pose().theta, r.ul(), r.ur(), r.ul_cmd(), r.ur_cmd(), mode_name(r.mode()));
  return line;
}

TruthLog::TruthLog(const std::string& path, const std::vector<std::string>& comments) : file_(path) {
  for (const std::string& c : comments) file_.append("# " + c + "\n");
  file_.append(std::string(kTruthHeader) + "\n");
  file_.flush();
}

void TruthLog::row(double t, const Robot& robot) {
  file_.append(truth_row(t, robot));
  file_.append("\n");
}

}  // namespace kerf::sim
