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

namespace {

// The bench's smooth blob (three lobes, a gentle bay; 1 m across), n vertices, each
// coordinate rounded to `grid` mm as a file written to fixed decimals rounds it.
geometry::Outline rounded_blob(size_t n, double grid) {
  geometry::Polyline ring;
  for (size_t i = 0; i < n; ++i) {
    const double t = 2.0 * kPi * static_cast<double>(i) / static_cast<double>(n);
    const double r = 500.0 * (1.0 + 0.12 * std::cos(3 * t) + 0.05 * std::sin(5 * t));
    ring.push_back({std::round(r * std::cos(t) / grid) * grid, std::round(r * std::sin(t) / grid) * grid});
  }
  return geometry::build_outline({{ring, "blob"}}, {});
}

// Section types and where each run starts (mm along the loop), as make_sections finds them.
struct Runs {
  std::string types;
  std::vector<double> starts;
};

Runs runs_of(const geometry::Outline& o, const planner::WasteMap& waste, const planner::PlannerConfig& cfg) {
  const planner::Curve curve(o.loops[0].points, cfg.waste_tol, 0.5 * cfg.coverage_tol, cfg.corner_angle);
  const planner::LoopSections secs = planner::make_sections(curve, waste, cfg, false);
  Runs r;
  for (const auto& run : secs.runs) {
    r.types += planner::to_char(run.type);
    r.starts.push_back(secs.samples[run.first].s);
  }
  return r;
}

}  // namespace

TEST(Sections, DenseRoundedDrawingClassifiesAsTheSparseOne) {
  // 10^4 vertices, and 10^5 rounded to 1 um: edges of 33 um whose directions the rounding
  // tilts by up to 3 % (as 10^6 vertices of 3 um written to 0.1 um).
  const geometry::Outline sparse_blob = rounded_blob(10000, 1e-9), dense_blob = rounded_blob(100000, 1e-3);
  const double tol = planner::PlannerConfig{}.waste_tol;
  const planner::WasteMap sparse_waste(sparse_blob, tol), dense_waste(dense_blob, tol);
  for (double rmin : {127.0, 40.0}) {
    SCOPED_TRACE(rmin);
    planner::PlannerConfig cfg;
    cfg.rmin = rmin;
    const Runs sparse = runs_of(sparse_blob, sparse_waste, cfg);
    const Runs dense = runs_of(dense_blob, dense_waste, cfg);
    EXPECT_EQ(dense.types, sparse.types);
    ASSERT_EQ(dense.starts.size(), sparse.starts.size());
    for (size_t i = 0; i < dense.starts.size(); ++i)
      EXPECT_NEAR(dense.starts[i], sparse.starts[i], 2.0 * rmin / 50.0) << i;  // a sample or two
  }
}
