// The paper's cardioid (a = 300 mm, Rmin 127 mm) drawn many ways: 500 to 20000 vertices,
// any start point, either direction (KERF_CARDIOID_VERBOSE=1 prints each plan's lengths). The plan must not depend on how it was drawn: every
// drawing complete, the cusp tip reached exactly, and the travel within 1 % of the others.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <numbers>

#include "check/check.hpp"
#include "path_distance.hpp"
#include "planner/section_planner.hpp"
#include "time_and_check.hpp"
#include "timing/timing.hpp"

using namespace kerf;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kA = 300.0;
const geometry::Point kTip{kA, 0.0};  // t = 0 of x = a(2cos t - cos 2t), y = a(2sin t - sin 2t)
// Every drawing's travel: 6.533 to 6.574 m measured, with a margin for how it is drawn.
constexpr double kTravelMm = 6600.0;

struct Drawing {
  int vertices;
  double start;  // parameter t of the first vertex, as a fraction of a turn
  bool clockwise;
};

// The cardioid with `vertices` points uniform in t from `start`, the cusp always a vertex
// (a CAD tool draws a corner as a vertex), listed clockwise or counter-clockwise.
geometry::Polyline draw(const Drawing& d) {
  std::vector<double> ts;
  const double t0 = 2 * kPi * d.start;
  for (int i = 0; i < d.vertices; ++i) ts.push_back(std::fmod(t0 + 2 * kPi * i / d.vertices, 2 * kPi));
  ts.push_back(0.0);
  std::sort(ts.begin(), ts.end());
  ts.erase(std::unique(ts.begin(), ts.end(), [](double a, double b) { return b - a < 1e-9; }), ts.end());
  // Start where the drawing starts, not at the cusp.
  const auto first = std::lower_bound(ts.begin(), ts.end(), std::fmod(t0, 2 * kPi) - 1e-12);
  std::rotate(ts.begin(), first, ts.end());
  geometry::Polyline ring;
  for (double t : ts) ring.push_back({kA * (2 * std::cos(t) - std::cos(2 * t)), kA * (2 * std::sin(t) - std::sin(2 * t))});
  if (d.clockwise) std::reverse(ring.begin(), ring.end());
  return ring;
}

std::vector<Drawing> drawings() {
  std::vector<Drawing> out;
  const int counts[] = {500, 1000, 2000, 5000, 20000};
  const double starts[] = {0.0, 0.137, 0.5, 0.81};
  for (size_t i = 0; i < 5; ++i)
    for (size_t j = 0; j < 4; ++j) out.push_back({counts[i], starts[(i + j) % 4], (i + j) % 2 == 1});
  return out;
}

}  // namespace

TEST(Cardioid, SamePlanHoweverItIsDrawn) {
  double lo = INFINITY, hi = 0.0;
  const bool verbose = std::getenv("KERF_CARDIOID_VERBOSE") != nullptr;
  for (const Drawing& d : drawings()) {
    SCOPED_TRACE(testing::Message() << d.vertices << " vertices from t = " << d.start << " turn"
                                    << (d.clockwise ? ", clockwise" : ""));
    const geometry::Polyline ring = draw(d);
    const geometry::Outline outline = geometry::build_outline({{ring, "cardioid"}}, {});
    const planner::PlannerConfig cfg{};
    const planner::Plan plan = planner::SectionPlanner(cfg).solve(outline);
    double uncut = 0.0;
    for (const auto& u : plan.unreachable) uncut += u.length;
    EXPECT_EQ(plan.status, planner::PlanStatus::Complete) << uncut << " mm unreachable";
    EXPECT_LE(test::distance_to_path(plan, kTip), 1e-6);
    // The branches by the tip reach farther into the last dead end than its own end, so one
    // of them is cut last and the plan ends there, lifted instead of backing out.
    ASSERT_FALSE(plan.path.empty());
    EXPECT_EQ(plan.path.back().kind, planner::MoveKind::S);
    EXPECT_GT(plan.path.back().direction, 0);
    EXPECT_LE(geometry::distance(plan.path.back().points.back().pose.p, kTip), 10.0);
    // One turn-round, made in the open waste outside one side of the notch: the dead end on
    // that side is cut first, from up to 2 Rmin before its junction, and the blade turns
    // round from inside it back to where it began (turn_round.hpp). Crossing the notch from
    // one dead end to the other instead travels 6.617 to 6.643 m.
    std::vector<const planner::PathRun*> links;
    for (const planner::PathRun& r : plan.path)
      if (r.kind == planner::MoveKind::Link && r.length() > 0) links.push_back(&r);
    ASSERT_EQ(links.size(), 1u);
    EXPECT_GT(links[0]->points.front().pose.p.y * links[0]->points.back().pose.p.y, 0.0);
    EXPECT_LE(plan.total_length(), kTravelMm);
    const check::CheckReport r = test::time_and_check(plan, outline, "cardioid");
    EXPECT_TRUE(r.ok()) << (r.violations.empty() ? "" : r.violations.front().message);
    lo = std::min(lo, plan.total_length());
    hi = std::max(hi, plan.total_length());
    if (verbose)
      std::cout << d.vertices << " " << d.start << " " << d.clockwise << ": total " << plan.total_length()
                << " cut " << plan.cutting_length() << " rev " << plan.reversing_length() << " link "
                << plan.link_length() << " uncut " << uncut << "\n";
  }
  EXPECT_LT(hi - lo, 0.01 * lo) << "travel from " << lo << " to " << hi << " mm";
}
