// The G-code exporter, checked by reading its programs back (gcode_reader.hpp): every move
// against the trajectory's geometry and timing, arcs kept as arcs, the cut and pilot-hole
// protocol; and every sample's program through LinuxCNC's own interpreter when installed.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <regex>
#include <set>
#include <sstream>

#include "exporters/gcode.hpp"
#include "planner/dubins.hpp"
#include "tests/gcode/gcode_reader.hpp"
#include "tests/support/tolerances.hpp"
#include "tests/timing/sample_plans.hpp"
#include "timing/timing.hpp"

using namespace kerf;
using planner::MoveKind;
using planner::PathPoint;
using planner::PathRun;

namespace {

constexpr double kPi = std::numbers::pi;
double deg(double r) { return r * 180.0 / kPi; }

// Distance from (px, py) to a move's geometry.
double distance_to(const test::GMove& m, double px, double py) {
  auto seg = [](double px_, double py_, double ax, double ay, double bx, double by) {
    const double dx = bx - ax, dy = by - ay, l2 = dx * dx + dy * dy;
    const double u = l2 > 0 ? std::clamp(((px_ - ax) * dx + (py_ - ay) * dy) / l2, 0.0, 1.0) : 0.0;
    return std::hypot(px_ - ax - u * dx, py_ - ay - u * dy);
  };
  if (m.g == 0 || m.g == 1) return seg(px, py, m.x0, m.y0, m.x, m.y);
  const double a0 = std::atan2(m.y0 - m.cy, m.x0 - m.cx), sw = m.sweep();
  double rel = std::atan2(py - m.cy, px - m.cx) - a0;
  if (sw > 0) {
    rel -= 2 * kPi * std::floor(rel / (2 * kPi));
    if (rel <= sw) return std::abs(std::hypot(px - m.cx, py - m.cy) - m.radius());
  } else {
    rel += 2 * kPi * std::floor(-rel / (2 * kPi));
    if (rel >= sw) return std::abs(std::hypot(px - m.cx, py - m.cy) - m.radius());
  }
  return std::min(std::hypot(px - m.x0, py - m.y0), std::hypot(px - m.x, py - m.y));
}

double distance_to_rows(const std::vector<formats::TrajectoryRow>& rows, size_t a, size_t b, double px, double py) {
  double best = INFINITY;
  for (size_t i = a; i <= b; ++i) {
    if (i == a) {
      best = std::min(best, std::hypot(px - rows[i].x, py - rows[i].y));
      continue;
    }
    const auto &p = rows[i - 1], &q = rows[i];
    const double dx = q.x - p.x, dy = q.y - p.y, l2 = dx * dx + dy * dy;
    const double u = l2 > 0 ? std::clamp(((px - p.x) * dx + (py - p.y) * dy) / l2, 0.0, 1.0) : 0.0;
    best = std::min(best, std::hypot(px - p.x - u * dx, py - p.y - u * dy));
  }
  return best;
}

struct Followed {
  std::vector<std::string> errors;
  size_t feed_moves = 0, arcs = 0, rows_covered = 0;
  double worst_row_to_move = 0, worst_move_to_rows = 0;
  double worst_time = 0;     // s, per move: program vs trajectory
  double program_time = 0;   // s: sum of length / F and dwells
};

// Walks the program's feed moves and the trajectory's rows together: each move starts where
// the rows are, the rows up to its end lie within tol of it and it within tol of them, it
// takes as long as they do, and C is their heading.
Followed follow(const test::GProgram& prog, const formats::Trajectory& traj, double tol) {
  Followed r;
  const auto& rows = traj.rows;
  constexpr double kAt = test::kGcodeRoundingMm;
  auto near = [&](size_t i, double x, double y) { return std::hypot(rows[i].x - x, rows[i].y - y) <= kAt; };
  size_t k = 0;
  auto err = [&](const test::GMove& m, const std::string& what) {
    if (r.errors.size() < 20) r.errors.push_back("line " + std::to_string(m.line) + ": " + what);
  };
  for (size_t d = 0; d < prog.dwells.size(); ++d) r.program_time += prog.dwells[d];
  for (const test::GMove& m : prog.moves) {
    if (m.g == 0) {
      // A placement: the blade goes in here; the rows of the next cut start here.
      while (k < rows.size() && !near(k, m.x, m.y)) ++k;
      if (k == rows.size()) err(m, "G0 to a place the trajectory never is");
      if (std::abs(m.c - deg(rows[std::min(k, rows.size() - 1)].theta)) > test::kGcodeDegrees)
        err(m, "C is not the heading at the placement");
      continue;
    }
    ++r.feed_moves;
    r.arcs += m.g != 1;
    r.program_time += 60.0 * m.length() / m.f;
    if (k >= rows.size() || !near(k, m.x0, m.y0)) {
      err(m, "does not start where the trajectory is");
      return r;
    }
    // Rows within the words' rounding of the start: the departure is the last stopped one
    // (a stop's rows are the vertex itself), else the nearest.
    size_t start = k;
    {
      size_t last = k;
      while (last + 1 < rows.size() && near(last + 1, m.x0, m.y0)) ++last;
      bool stopped = false;
      for (size_t i = k; i <= last; ++i) {
        const double d = std::hypot(rows[i].x - m.x0, rows[i].y - m.y0);
        if (rows[i].dir == 0) {
          start = i;
          stopped = true;
        } else if (!stopped && d < std::hypot(rows[start].x - m.x0, rows[start].y - m.y0)) {
          start = i;
        }
      }
      k = start;
    }
    size_t e = k + 1;
    bool found = false;
    for (; e < rows.size(); ++e) {
      const double dist = distance_to(m, rows[e].x, rows[e].y);
      if (dist > tol) break;
      r.worst_row_to_move = std::max(r.worst_row_to_move, dist);
      if (near(e, m.x, m.y)) {
        found = true;
        break;
      }
    }
    if (found) {
      // The arrival is the first stopped row near the end, else the nearest row.
      size_t best = e;
      for (size_t i = e; i < rows.size() && near(i, m.x, m.y); ++i) {
        if (rows[i].dir == 0) {
          best = i;
          break;
        }
        if (std::hypot(rows[i].x - m.x, rows[i].y - m.y) < std::hypot(rows[best].x - m.x, rows[best].y - m.y))
          best = i;
      }
      e = best;
    }
    if (!found) {
      err(m, "the trajectory leaves the move before its end");
      return r;
    }
    r.rows_covered += e - start;
    const double len = m.length();
    const int n = std::max(2, static_cast<int>(std::ceil(len / 0.25)));
    for (int s = 0; s <= n; ++s) {
      double px, py;
      m.at(static_cast<double>(s) / n, px, py);
      r.worst_move_to_rows = std::max(r.worst_move_to_rows, distance_to_rows(rows, start, e, px, py));
    }
    if (std::abs(m.c - deg(rows[e].theta)) > test::kGcodeDegrees)
      err(m, "C " + std::to_string(m.c) + " is not the heading " + std::to_string(deg(rows[e].theta)));
    if (std::abs(m.c - m.c0) > 180.0) err(m, "C jumps by more than half a turn");
    const double t_rows = rows[e].t - rows[start].t;
    const double t_prog = 60.0 * len / m.f;
    r.worst_time = std::max(r.worst_time, std::abs(t_rows - t_prog));
    k = e;
  }
  return r;
}

formats::Trajectory timed(const planner::Plan& p) {
  formats::TrajectoryMeta meta;
  meta.source = "test";
  meta.kerf_version = "test";
  return timing::time_plan(p, {}, meta);
}

PathRun from_dubins(const planner::DubinsPath& d, MoveKind kind, int section, int cut) {
  PathRun r;
  r.kind = kind;
  r.section = section;
  r.cut = cut;
  const auto poses = planner::sample(d, 5.0, 0.01);
  r.points.push_back({poses.front(), 0.0});
  double s = 0;
  for (size_t i = 1; i < poses.size(); ++i) {
    const double mid = s + 0.5 * geometry::distance(poses[i - 1].p, poses[i].p);
    s += geometry::distance(poses[i - 1].p, poses[i].p);
    const size_t seg = mid < d.lengths[0] ? 0 : (mid < d.lengths[0] + d.lengths[1] ? 1 : 2);
    r.points.push_back({poses[i], planner::curvature(d.segments[seg])});
  }
  for (const auto& seg : d.segments)
    if (seg.length > 0) r.exact.push_back(seg);
  return r;
}

PathRun reversed(const PathRun& f) {
  PathRun r = f;
  r.direction = -1;
  r.exact.clear();  // as the planner does: reverse runs carry no exact geometry
  std::reverse(r.points.begin(), r.points.end());
  // Each point's kappa belongs to the motion arriving at it: the retraced forward step.
  for (size_t i = 1; i < r.points.size(); ++i) r.points[i].kappa = f.points[f.points.size() - i].kappa;
  r.points[0].kappa = 0;
  return r;
}

planner::Plan dubins_and_back() {
  planner::Plan p;
  p.config.rmin = 127.0;
  const auto d = planner::shortest_dubins({{0, 0}, 0}, {{300, 150}, kPi}, 127.0);
  p.path.push_back(from_dubins(d, MoveKind::Link, -1, 0));
  p.path.push_back(reversed(p.path.back()));
  return p;
}

TEST(Gcode, DubinsArcsStayArcsAndReversalsRetraceThem) {
  const planner::Plan p = dubins_and_back();
  const auto traj = timed(p);
  const std::string g = exporters::gcode_program(p, traj);
  const test::GProgram prog = test::read_gcode(g);
  // Forward: the Dubins words' arcs and line; back: the same arcs, the other way round.
  size_t g2 = prog.count("G2"), g3 = prog.count("G3");
  EXPECT_GE(g2 + g3, 4u) << g;
  EXPECT_LE(prog.count("G1"), 2u) << g;
  const Followed f = follow(prog, traj, test::kGcodeArcMm);
  EXPECT_TRUE(f.errors.empty()) << f.errors.front() << "\n" << g;
  EXPECT_LE(f.worst_time, test::kGcodeTimeSeconds);
  EXPECT_NEAR(f.program_time, timing::duration(traj), 1e-3);
  // The reversal keeps the heading: C comes back to where it started.
  EXPECT_NEAR(prog.moves.back().c, prog.moves.front().c, test::kGcodeDegrees);
  EXPECT_NE(g.find("G21 G90 G17 G94"), std::string::npos);
  EXPECT_EQ(prog.count("M3"), 1u);
  EXPECT_EQ(prog.count("M5"), 1u);
  EXPECT_GE(prog.dwells.size(), 3u);  // two junctions of the word, the reversal
}

TEST(Gcode, CircularPolylinesBecomeArcs) {
  planner::Plan p;
  p.config.rmin = 127.0;
  PathRun r;
  r.kind = MoveKind::O;
  r.section = 0;
  const double R = 200.0;
  const int n = 600;
  for (int i = 0; i <= n; ++i) {
    const double a = 1.5 * kPi * i / n;
    r.points.push_back({{{R * std::cos(a), R * std::sin(a)}, a + 0.5 * kPi}, i == 0 ? 0.0 : 1.0 / R});
  }
  p.path.push_back(r);
  const auto traj = timed(p);
  const test::GProgram prog = test::read_gcode(exporters::gcode_program(p, traj));
  EXPECT_EQ(prog.count("G1"), 0u);
  EXPECT_GE(prog.count("G3"), 3u);  // 270 degrees in arcs of at most 120
  for (const auto& m : prog.moves)
    if (m.g == 3) {
      EXPECT_NEAR(m.cx, 0.0, 1e-3);
      EXPECT_NEAR(m.radius(), R, 1e-3);
    }
  const Followed f = follow(prog, traj, test::kGcodeArcMm);
  EXPECT_TRUE(f.errors.empty()) << f.errors.front();
  // Without fitting: one G1 per vertex.
  exporters::GcodeOptions o;
  o.fit_arcs = false;
  const test::GProgram lines = test::read_gcode(exporters::gcode_program(p, traj, o));
  EXPECT_EQ(lines.count("G1"), static_cast<size_t>(n));
}

planner::Plan two_cuts_with_pilot() {
  planner::Plan p = dubins_and_back();
  const auto d = planner::shortest_dubins({{500, 500}, 0}, {{700, 500}, 0}, 127.0);
  p.path.push_back(from_dubins(d, MoveKind::Link, -1, 1));
  p.pilot_holes.push_back({0, {500, 500}, true, {500, 500}});
  return p;
}

TEST(Gcode, PilotHolesStopTheProgramOrDrill) {
  const planner::Plan p = two_cuts_with_pilot();
  const auto traj = timed(p);
  const std::string g = exporters::gcode_program(p, traj);
  const test::GProgram prog = test::read_gcode(g);
  EXPECT_EQ(prog.program_stops.size(), 1u);
  EXPECT_EQ(prog.count("M3"), 2u);
  EXPECT_EQ(prog.count("M5"), 2u);
  EXPECT_NE(g.find("(PILOT HOLE at X500.0000 Y500.0000"), std::string::npos) << g;
  const Followed f = follow(prog, traj, test::kGcodeArcMm);
  EXPECT_TRUE(f.errors.empty()) << f.errors.front();
  exporters::GcodeOptions o;
  o.drills = true;
  const test::GProgram drilled = test::read_gcode(exporters::gcode_program(p, traj, o));
  EXPECT_EQ(drilled.program_stops.size(), 0u);
  EXPECT_EQ(drilled.drill_cycles, 1u);
}

TEST(Gcode, PilotHoleTouchingTheCurveIsDrilledAtItsCentre) {
  planner::Plan p = two_cuts_with_pilot();
  p.pilot_holes.back().at = {500, 495};  // a hole of radius 5 whose rim the blade starts from
  const auto traj = timed(p);
  EXPECT_NE(exporters::gcode_program(p, traj).find("(PILOT HOLE at X500.0000 Y495.0000: drill it, put the blade in it at "
                                                   "X500.0000 Y500.0000"),
            std::string::npos);
  exporters::GcodeOptions o;
  o.drills = true;
  const std::string g = exporters::gcode_program(p, traj, o);
  const size_t drill = g.find("G81 X500.0000 Y495.0000"), rim = g.find("G0 X500.0000 Y500.0000");
  ASSERT_NE(drill, std::string::npos) << g;
  ASSERT_NE(rim, std::string::npos) << g;
  EXPECT_LT(drill, rim);
  const Followed f = follow(test::read_gcode(g), traj, test::kGcodeArcMm);
  EXPECT_TRUE(f.errors.empty()) << f.errors.front();
}

TEST(Gcode, RejectsAForeignTrajectory) {
  const planner::Plan p = dubins_and_back();
  planner::Plan q = p;
  q.path[0].points[3].pose.p.x += 1.0;
  EXPECT_THROW(exporters::gcode_program(q, timed(p)), std::invalid_argument);
}

// The program can be made from a trajectory file as well as from the time law's rows: the
// file's 6 decimals keep every vertex's row within the exporter's match distance.
TEST(Gcode, FromATrajectoryFile) {
  const test::SamplePlan& sp = test::sample_plan("cardioid.svg");
  const std::string path = (std::filesystem::temp_directory_path() / "kerf_gcode_cardioid.traj.csv").string();
  formats::write_trajectory(path, sp.traj);
  const formats::Trajectory back = formats::read_trajectory(path);
  std::filesystem::remove(path);
  const test::GProgram a = test::read_gcode(exporters::gcode_program(sp.plan, sp.traj));
  const test::GProgram b = test::read_gcode(exporters::gcode_program(sp.plan, back));
  ASSERT_EQ(a.moves.size(), b.moves.size());
  EXPECT_EQ(a.dwells.size(), b.dwells.size());
  const Followed f = follow(b, back, test::kGcodeArcMm);
  EXPECT_TRUE(f.errors.empty()) << f.errors.front();
}

// Every sample's program read back against its trajectory.
class SampleGcode : public ::testing::TestWithParam<std::string> {};

TEST_P(SampleGcode, FollowsTheTrajectory) {
  const test::SamplePlan& sp = test::sample_plan(GetParam());
  const std::string g = exporters::gcode_program(sp.plan, sp.traj);
  const test::GProgram prog = test::read_gcode(g);
  const Followed f = follow(prog, sp.traj, test::kGcodeArcMm);
  ASSERT_TRUE(f.errors.empty()) << f.errors.front();
  EXPECT_LE(f.worst_row_to_move, test::kGcodeArcMm);
  EXPECT_LE(f.worst_move_to_rows, test::kGcodeArcMm);
  EXPECT_LE(f.worst_time, test::kGcodeTimeSeconds);
  EXPECT_NEAR(f.program_time, timing::duration(sp.traj), test::kGcodeTimeSeconds * static_cast<double>(f.feed_moves));
  // Cuts: each between M3 and M5.
  std::set<int> cuts;
  for (const auto& r : sp.traj.rows) cuts.insert(r.cut);
  EXPECT_EQ(prog.count("M3"), cuts.size());
  EXPECT_EQ(prog.count("M5"), cuts.size());
  size_t used_pilots = 0;
  for (const auto& h : sp.plan.pilot_holes) used_pilots += h.used;
  EXPECT_GE(prog.program_stops.size(), used_pilots);
  // Exact arcs of the plan are arcs of the program: each one's midpoint lies on a G2/G3
  // with its centre and radius.
  size_t exact_arcs = 0, kept = 0;
  for (const PathRun& run : sp.plan.path)
    for (const auto& s : run.exact) {
      if (s.kind == planner::SegmentKind::Straight || s.length < 1.0) continue;
      ++exact_arcs;
      const geometry::Pose mid = planner::pose_at(s, 0.5 * s.length);
      for (const auto& m : prog.moves)
        if (m.g >= 2 && std::hypot(m.cx - s.centre.x, m.cy - s.centre.y) < 1e-3 &&
            std::abs(m.radius() - s.radius) < 1e-3 && distance_to(m, mid.p.x, mid.p.y) < 1e-3) {
          ++kept;
          break;
        }
    }
  EXPECT_EQ(kept, exact_arcs);
  std::printf("[ figures  ] %s: %zu feed moves (%zu arcs), %zu rows followed; rows to moves %.4f mm, "
              "moves to rows %.4f mm; worst move time %.2e s; program %.1f s, trajectory %.1f s; %zu exact arcs kept\n",
              sp.name.c_str(), f.feed_moves, f.arcs, f.rows_covered, f.worst_row_to_move, f.worst_move_to_rows,
              f.worst_time, f.program_time, timing::duration(sp.traj), exact_arcs);
}

INSTANTIATE_TEST_SUITE_P(Samples, SampleGcode, ::testing::ValuesIn(test::sample_drawings()), test::sample_test_name);

// LinuxCNC's standalone interpreter: it must accept every program, and its canonical moves
// must be ours (same count of lines and arcs, same arc ends, centres and directions).
std::string rs274_path() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const auto exe = std::filesystem::path(dir) / "rs274";
    if (!dir.empty() && std::filesystem::exists(exe)) return exe.string();
  }
  return "";
}

struct Rs274Result {
  int status = -1;
  std::string log, canon;
};

Rs274Result run_rs274(const std::string& exe, const std::string& program, const std::string& stem) {
  const auto dir = std::filesystem::temp_directory_path() / "kerf_rs274";
  std::filesystem::create_directories(dir);
  const std::string in = (dir / (stem + ".ngc")).string(), out = (dir / (stem + ".canon")).string(),
                    log = (dir / (stem + ".log")).string();
  std::ofstream(in) << program;
  // One rs274 at a time: two running at once (ctest -j2) can die of SIGBUS in LinuxCNC's
  // shared state. flock(1) is util-linux, on every Debian machine.
  const std::string lock = (dir / ".rs274.lock").string();
  const std::string cmd =
      "flock '" + lock + "' " + exe + " -g '" + in + "' '" + out + "' < /dev/null > '" + log + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  Rs274Result r;
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  std::ifstream l(log), c(out);
  std::stringstream ls, cs;
  ls << l.rdbuf();
  cs << c.rdbuf();
  r.log = ls.str();
  r.canon = cs.str();
  return r;
}

void expect_rs274_agrees(const std::string& program, const std::string& stem) {
  const std::string exe = rs274_path();
  if (exe.empty()) GTEST_SKIP() << "rs274 not installed (Debian linuxcnc-uspace): LinuxCNC check skipped";
  const Rs274Result r = run_rs274(exe, program, stem);
  ASSERT_EQ(r.status, 0) << r.log;
  const test::GProgram prog = test::read_gcode(program);
  std::vector<const test::GMove*> arcs;
  size_t lines = 0;
  for (const auto& m : prog.moves) {
    if (m.g >= 2) arcs.push_back(&m);
    lines += m.g == 1;
  }
  const std::regex arc_re(R"(ARC_FEED\(([^)]*)\))");
  std::vector<std::vector<double>> canon_arcs;
  for (auto it = std::sregex_iterator(r.canon.begin(), r.canon.end(), arc_re); it != std::sregex_iterator(); ++it) {
    std::vector<double> v;
    std::stringstream s((*it)[1].str());
    std::string tok;
    while (std::getline(s, tok, ',')) v.push_back(std::stod(tok));
    canon_arcs.push_back(v);
  }
  size_t straight = 0;
  for (size_t pos = r.canon.find("STRAIGHT_FEED("); pos != std::string::npos;
       pos = r.canon.find("STRAIGHT_FEED(", pos + 1))
    ++straight;
  // G81 feeds down once per hole.
  EXPECT_EQ(straight, lines + prog.drill_cycles);
  ASSERT_EQ(canon_arcs.size(), arcs.size());
  for (size_t i = 0; i < arcs.size(); ++i) {
    const auto& v = canon_arcs[i];
    ASSERT_EQ(v.size(), 9u);  // end x y, centre x y, rotation, z, a b c
    EXPECT_NEAR(v[0], arcs[i]->x, 1e-4);
    EXPECT_NEAR(v[1], arcs[i]->y, 1e-4);
    EXPECT_NEAR(v[2], arcs[i]->cx, 1e-4);
    EXPECT_NEAR(v[3], arcs[i]->cy, 1e-4);
    EXPECT_EQ(v[4] > 0, arcs[i]->g == 3) << "line " << arcs[i]->line;
    EXPECT_NEAR(v[8], arcs[i]->c, 1e-4);
  }
  std::printf("[ figures  ] rs274 %s: accepted, %zu STRAIGHT_FEED, %zu ARC_FEED\n", stem.c_str(), straight,
              canon_arcs.size());
}

class SampleRs274 : public ::testing::TestWithParam<std::string> {};

TEST_P(SampleRs274, LinuxCncAcceptsIt) {
  const test::SamplePlan& sp = test::sample_plan(GetParam());
  std::string stem = GetParam();
  expect_rs274_agrees(exporters::gcode_program(sp.plan, sp.traj), stem);
}

INSTANTIATE_TEST_SUITE_P(Samples, SampleRs274, ::testing::ValuesIn(test::sample_drawings()), test::sample_test_name);

TEST(Rs274, AcceptsPilotHolesStoppedOrDrilled) {
  const planner::Plan p = two_cuts_with_pilot();
  expect_rs274_agrees(exporters::gcode_program(p, timed(p)), "pilot_m0");
  exporters::GcodeOptions o;
  o.drills = true;
  expect_rs274_agrees(exporters::gcode_program(p, timed(p), o), "pilot_drilled");
  planner::Plan rim = p;
  rim.pilot_holes.back().at = {500, 495};
  expect_rs274_agrees(exporters::gcode_program(rim, timed(rim)), "pilot_rim_m0");
  expect_rs274_agrees(exporters::gcode_program(rim, timed(rim), o), "pilot_rim_drilled");
}

// The plate's holes with a 10 mm blade: each hole is cut from a pilot hole, so the program
// changes cut four times and stops (or drills) for each.
TEST(Gcode, PlateHolesFromPilotHoles) {
  const test::SamplePlan& sp = test::sample_plan("plate_holes.dxf", 10.0);
  size_t used = 0;
  for (const auto& h : sp.plan.pilot_holes) used += h.used;
  ASSERT_GE(used, 1u);
  const std::string g = exporters::gcode_program(sp.plan, sp.traj);
  const test::GProgram prog = test::read_gcode(g);
  // A stop at every cut's start but a first one that is not a pilot hole: pilot holes, and
  // placing the blade at the outer boundary after the holes (it cannot lift).
  std::set<int> cuts;
  for (const auto& r : sp.traj.rows) cuts.insert(r.cut);
  bool first_pilot = false;
  for (const auto& h : sp.plan.pilot_holes)
    first_pilot |= std::hypot(h.at.x - sp.traj.rows.front().x, h.at.y - sp.traj.rows.front().y) < 1e-3;
  EXPECT_EQ(prog.program_stops.size(), cuts.size() - (first_pilot ? 0 : 1));
  EXPECT_EQ(prog.count("M3"), cuts.size());
  for (const auto& h : sp.plan.pilot_holes) {
    char at[96];
    std::snprintf(at, sizeof at, "PILOT HOLE at X%.4f Y%.4f", h.at.x, h.at.y);
    EXPECT_NE(g.find(at), std::string::npos) << at;
  }
  const Followed f = follow(prog, sp.traj, test::kGcodeArcMm);
  EXPECT_TRUE(f.errors.empty()) << f.errors.front();
  EXPECT_NEAR(f.program_time, timing::duration(sp.traj), test::kGcodeTimeSeconds * static_cast<double>(f.feed_moves));
  exporters::GcodeOptions o;
  o.drills = true;
  EXPECT_EQ(test::read_gcode(exporters::gcode_program(sp.plan, sp.traj, o)).drill_cycles, used);
}

TEST(Rs274, PlateHolesFromPilotHoles) {
  const test::SamplePlan& sp = test::sample_plan("plate_holes.dxf", 10.0);
  expect_rs274_agrees(exporters::gcode_program(sp.plan, sp.traj), "plate_holes_rmin10");
  exporters::GcodeOptions o;
  o.drills = true;
  expect_rs274_agrees(exporters::gcode_program(sp.plan, sp.traj, o), "plate_holes_rmin10_drilled");
}

}  // namespace
