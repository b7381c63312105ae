// Sections do not depend on how densely the drawing was flattened (docs/design.md, planner step 2), and the
// classes follow the paper's definitions on shapes whose answer is known.
#include <gtest/gtest.h>

#include <numbers>

#include "geometry/flatten.hpp"
#include "geometry/ring.hpp"
#include "planner/section_planner.hpp"
#include "planner/sections.hpp"
#include "tests/support/tolerances.hpp"

using namespace kerf;

namespace {

constexpr double kPi = std::numbers::pi;

// A plate 800 x 500 mm with corners of radius `corner`, and a round hole of radius 300 mm
// (a 2*Rmin disc fits inside it), every arc flattened to `chord_tol`.
geometry::Outline plate(double corner, double chord_tol) {
  geometry::Polyline ring;
  auto arc = [&](geometry::Polyline& out, geometry::Point c, double r, double a0, double sweep) {
    auto pts = geometry::flatten_arc(c, r, a0, sweep, chord_tol);
    out.insert(out.end(), pts.begin(), pts.end() - 1);
  };
  const double w = 1000, h = 800;
  arc(ring, {w - corner, corner}, corner, -kPi / 2, kPi / 2);
  arc(ring, {w - corner, h - corner}, corner, 0, kPi / 2);
  arc(ring, {corner, h - corner}, corner, kPi / 2, kPi / 2);
  arc(ring, {corner, corner}, corner, kPi, kPi / 2);
  geometry::Polyline hole;
  arc(hole, {w / 2, h / 2}, 300, 0, 2 * kPi);
  return geometry::build_outline({{ring, "plate"}, {hole, "hole"}}, {});
}

struct Summary {
  std::string types;  // section types in loop order, starting from the longest O
  std::vector<double> lengths;
};

Summary summarize(const planner::Plan& plan) {
  Summary s;
  size_t start = 0;
  for (size_t i = 0; i < plan.sections.size(); ++i)
    if (plan.sections[i].length > plan.sections[start].length) start = i;
  for (size_t k = 0; k < plan.sections.size(); ++k) {
    const auto& sec = plan.sections[(start + k) % plan.sections.size()];
    s.types += planner::to_char(sec.type);
    s.lengths.push_back(sec.length);
  }
  return s;
}

}  // namespace

TEST(Sections, SameSectionsWhateverTheFlatteningDensity) {
  const planner::SectionPlanner planner(planner::PlannerConfig{});
  const Summary fine = summarize(planner.solve(plate(40, 0.0005)));
  for (double tol : {0.002, 0.01, 0.02}) {
    SCOPED_TRACE(tol);
    const geometry::Outline o = plate(40, tol);
    const Summary s = summarize(planner.solve(o));
    EXPECT_EQ(s.types, fine.types);
    ASSERT_EQ(s.lengths.size(), fine.lengths.size());
    for (size_t i = 0; i < s.lengths.size(); ++i)
      // Section ends sit on samples (Rmin/50 apart): each end may move by one sample.
      EXPECT_NEAR(s.lengths[i], fine.lengths[i], 2.0 * planner::auto_step({}, 1e9) + 0.01 * fine.lengths[i]) << i;
  }
  // Corners of radius 40 < Rmin on the closure are C, the sides O; the hole is one O.
  EXPECT_EQ(fine.types, "OCOCOCOCO");
}

TEST(Sections, LoosePlateIsAllOutside) {
  // Corners of radius 200 >= Rmin: one O section round each loop, the hole from a pilot
  // hole, everything cut once with no reversing.
  const planner::Plan plan = planner::SectionPlanner(planner::PlannerConfig{}).solve(plate(200, 0.01));
  ASSERT_EQ(plan.sections.size(), 2u);
  for (const auto& s : plan.sections) EXPECT_EQ(s.type, planner::SectionType::O);
  EXPECT_EQ(plan.status, planner::PlanStatus::Complete);
  EXPECT_NEAR(plan.cutting_length(), plan.sections[0].length + plan.sections[1].length,
              0.01 * plan.sections[0].length);
  EXPECT_EQ(plan.reversing_length(), 0.0);
  ASSERT_EQ(plan.pilot_holes.size(), 1u);
  EXPECT_EQ(plan.pilot_holes[0].loop, 1);
}

TEST(Sections, NarrowSlotIsInteriorWithSawToothEnd) {
  // A 60 mm slot into a square: its walls are inside the closure (I), its flat end is tight
  // and inside (S corners), the mouth corners are convex on the closure (C).
  geometry::Polyline ring{{0, 0}, {270, 0}, {270, 300}, {330, 300}, {330, 0}, {600, 0}, {600, 600}, {0, 600}};
  const planner::Plan plan = planner::SectionPlanner(planner::PlannerConfig{}).solve(
      geometry::build_outline({{ring, "slot"}}, {}));
  const planner::TypeCounts counts = planner::count_by_type(plan.sections);
  EXPECT_GE(counts.of(planner::SectionType::I), 2);
  EXPECT_GE(counts.of(planner::SectionType::S), 1);
  EXPECT_GE(counts.of(planner::SectionType::C), 4);
  EXPECT_GT(plan.reversing_length(), 2 * 250.0);  // both walls reversed out
}

TEST(Sections, KerfOffsetMovesThePathIntoWaste) {
  planner::PlannerConfig cfg;
  cfg.kerf = 2.0;
  const planner::Plan plan = planner::SectionPlanner(cfg).solve(plate(200, 0.01));
  // The followed curve is the drawing grown by half the kerf: 1 mm all round.
  const geometry::Outline drawn = plate(200, 0.01);
  const double grown = std::abs(geometry::signed_area(plan.target.loops[0].points));
  const double base = std::abs(geometry::signed_area(drawn.loops[0].points));
  const double perimeter = geometry::perimeter(drawn.loops[0].points);
  EXPECT_NEAR(grown - base, 1.0 * perimeter + kPi * 1.0, 0.01 * perimeter);
  // The hole shrinks by the same 1 mm.
  const double hole = std::abs(geometry::signed_area(plan.target.loops[1].points));
  EXPECT_NEAR(hole, kPi * 299.0 * 299.0, 0.001 * kPi * 299.0 * 299.0);
}
