// The trajectory writer's decimals (formats/trajectory.cpp): its integer fast path must write
// what std::to_chars(fixed, decimals) writes, digit for digit, for every value, including
// those next to a tie, large ones, tiny negatives (written "0.000000") and -0.
#include <gtest/gtest.h>
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "formats/trajectory.hpp"

namespace kerf::test {
namespace {

// The writer's rule before the fast path: to_chars, and a "-0.000..." without its sign.
std::string reference(double v, int decimals) {
  char buf[400];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  EXPECT_EQ(ec, std::errc());
  std::string s(buf, end);
  if (s.front() == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

// Values of every kind the columns see, and the hard ones: halves of the last decimal and
// their neighbours one and two ulps away, integers, powers of two, huge and tiny values.
std::vector<double> values(int decimals) {
  std::vector<double> out = {0.0, -0.0, 1.0, -1.0, 0.5, -0.5, 1e-7, -1e-7, -4e-7, -5e-7, -6e-7, 123456.0,
                             1e11, -1e11, 3e12, -3e12, 1e15, 1e40, -1e40,
                             std::numeric_limits<double>::denorm_min(), -std::numeric_limits<double>::min()};
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), exponent(-12.0, 7.0);
  for (int i = 0; i < 20000; ++i) {
    out.push_back(unit(rng) * 2000.0);
    out.push_back(unit(rng) * std::pow(10.0, exponent(rng)));
  }
  const double scale = std::pow(10.0, decimals);
  std::uniform_int_distribution<long long> k(-2000000000LL, 2000000000LL);
  for (int i = 0; i < 5000; ++i) {
    double tie = (static_cast<double>(k(rng)) + 0.5) / scale;
    for (int step = 0; step < 3; ++step) {
      out.push_back(tie);
      out.push_back(std::nextafter(tie, 1e300));
      out.push_back(std::nextafter(tie, -1e300));
      tie = std::nextafter(tie, 1e300);
    }
  }
  for (int e = -40; e < 40; ++e) out.push_back(std::ldexp(1.0, e)), out.push_back(-std::ldexp(3.0, e));
  return out;
}

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(TrajectoryWriter, FastDecimalsAreToCharsDecimals) {
  // Columns t, x, y, v carry 6 decimals, theta 9, kappa 10 (docs/formats.md).
  const std::vector<double> six = values(6), nine = values(9), ten = values(10);
  formats::Trajectory tr;
  tr.meta.rmin = 127;
  tr.meta.feed = 26.6;
  tr.meta.dt = 0.05;
  tr.meta.source = "decimals";
  tr.meta.kerf_version = "test";
  for (size_t i = 0; i < six.size(); ++i) {
    formats::TrajectoryRow r;
    r.t = r.x = six[i];
    r.y = -six[i];
    r.v = six[(i * 7919) % six.size()];
    r.theta = nine[i % nine.size()];
    r.kappa = ten[i % ten.size()];
    r.kind = 'O';
    tr.rows.push_back(r);
  }
  const std::string path =
      (std::filesystem::temp_directory_path() / ("kerf_decimals_" + std::to_string(::getpid()) + ".traj.csv")).string();
  formats::write_trajectory(path, tr);
  std::istringstream text(slurp(path));
  std::filesystem::remove(path);
  std::string line;
  for (int i = 0; i < 3; ++i) std::getline(text, line);  // magic, metadata, header
  size_t checked = 0;
  for (const formats::TrajectoryRow& r : tr.rows) {
    ASSERT_TRUE(std::getline(text, line));
    const std::string want = reference(r.t, 6) + "," + reference(r.x, 6) + "," + reference(r.y, 6) + "," +
                             reference(r.theta, 9) + "," + reference(r.v, 6) + "," + reference(r.kappa, 10) +
                             ",0,0,-1,O";
    ASSERT_EQ(line, want) << "row " << checked;
    ++checked;
  }
  EXPECT_EQ(checked, six.size());
  EXPECT_GT(checked, 80000u);
}

}  // namespace
}  // namespace kerf::test
