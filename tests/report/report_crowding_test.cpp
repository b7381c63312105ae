// The report does not crowd (docs/report.md): labels and order numbers never cover each other,
// never leave the map (so never reach the legend), and the legend always fits the side panel.
// Asserted from the drawing code's own placement records (exporters::overview_placement).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "exporters/report.hpp"
#include "report_support.hpp"

namespace kerf::test {
namespace {

using exporters::ReportBox;
using exporters::ReportPlacement;

Polyline circle(Point c, double r, bool clockwise) {
  Polyline p;
  constexpr int kSides = 48;
  for (int i = 0; i < kSides; ++i) {
    const double a = (clockwise ? -1.0 : 1.0) * 2.0 * M_PI * i / kSides;
    p.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
  }
  return p;
}

// A 400 mm sheet with an 8 x 8 grid of 12 mm holes, 50 mm apart: every hole has a pilot hole
// drilled at its centre and is cut from it (an I section with its order number), and every
// other hole also has an unreachable stretch with a proposed pilot hole and a relief cut.
// On the A4 overview the holes are about 55 pt apart: the labels cannot all fit.
ReportInput sheet_with_64_pilot_holes() {
  ReportInput in;
  in.summary.source_file = "sheet64.dxf";
  in.summary.rmin = 127.0;
  in.summary.feed = 26.6;
  in.summary.complete = false;
  in.loops.push_back({{{0, 0}, {400, 0}, {400, 400}, {0, 400}}, 0, false});
  in.parts.push_back({0, {}});
  in.sections.push_back({0, 0, 'O', 0.0, 0.0, 1600.0, 64, 1, 60.0});
  for (int i = 0; i < 64; ++i) {
    const Point c{25.0 + 50.0 * (i % 8), 25.0 + 50.0 * (i / 8)};
    const int loop = static_cast<int>(in.loops.size());
    in.loops.push_back({circle(c, 6.0, true), 0, true});
    in.parts[0].holes.push_back(loop);
    const double perimeter = 2.0 * M_PI * 6.0;
    in.sections.push_back({i + 1, loop, 'I', 0.0, 0.5 * perimeter, 0.5 * perimeter, i, 1, 5.0});
    in.pilot_holes.push_back({loop, c, true});
    if (i % 2 == 0) {
      exporters::ReportUnreachable u;
      u.loop = loop;
      u.s0 = 0.5 * perimeter;
      u.s1 = perimeter;
      u.length = 0.5 * perimeter;
      for (int k = 24; k <= 48; ++k) u.points.push_back(in.loops.back().points[static_cast<size_t>(k % 48)]);
      u.pilot_hole = c + Point{0.0, -3.0};
      u.relief_cut = {c + Point{-6.0, 0.0}, c + Point{-20.0, 0.0}};
      u.reason = "tighter than Rmin";
      in.unreachable.push_back(u);
    }
  }
  return in;
}

void expect_uncrowded(const ReportPlacement& p) {
  for (size_t i = 0; i < p.labels.size(); ++i) {
    const ReportBox& a = p.labels[i];
    EXPECT_TRUE(p.map.contains(a)) << "label " << i << " leaves the map";
    EXPECT_FALSE(a.intersects(p.legend)) << "label " << i << " covers the legend";
    for (size_t j = i + 1; j < p.labels.size(); ++j)
      EXPECT_FALSE(a.intersects(p.labels[j])) << "labels " << i << " and " << j << " overlap at (" << a.x << ", "
                                              << a.y << ")";
  }
  EXPECT_GT(p.legend.h, 100.0);  // it was drawn
  EXPECT_TRUE(p.legend_room.contains(p.legend)) << "legend ends at " << p.legend.y + p.legend.h << " pt, its room at "
                                                << p.legend_room.y + p.legend_room.h << " pt";
}

TEST(ReportCrowding, SixtyFourPilotHolesNeverOverlapAndTheLegendFits) {
  const ReportPlacement p = exporters::overview_placement(sheet_with_64_pilot_holes());
  expect_uncrowded(p);
  // Crowded, not empty: most of the 65 order numbers and of the hole and stretch labels are
  // there; what found no free place is counted.
  EXPECT_GE(p.labels.size(), 64u);
  EXPECT_GT(p.dropped, 0u);
}

TEST(ReportCrowding, ManyLongWarningsLeaveTheLegendItsRoom) {
  ReportInput in = sheet_with_64_pilot_holes();
  for (int i = 0; i < 40; ++i)
    in.summary.warnings.push_back("loop " + std::to_string(i + 1) +
                                  " (hole): no room for a 2*Rmin disc anywhere on its waste side; left to pilot "
                                  "holes, which the plan drills at the centre of the hole before cutting it");
  expect_uncrowded(exporters::overview_placement(in));
}

TEST(ReportCrowding, AnUncrowdedPlanKeepsEveryLabel) {
  const ReportPlacement p = exporters::overview_placement(synthetic_input());
  expect_uncrowded(p);
  EXPECT_EQ(p.dropped, 0u);
  EXPECT_GE(p.labels.size(), 5u);  // 4 order numbers, START, the pilot hole, unreachable, relief cut
}

TEST(ReportCrowding, EverySampleIsUncrowded) {
  for (const char* name : {"cardioid.svg", "blob.svg", "rounded_cut.dxf", "units_inches.svg"}) {
    SCOPED_TRACE(name);
    expect_uncrowded(exporters::overview_placement(plan_sample(name).input));
  }
}

}  // namespace
}  // namespace kerf::test
