// A blob 3.3 m round with +-0.5 mm noise drawn smoothly through random offsets every ~3 mm
// (a digitised outline): at Rmin 127 its loop falls apart into short C chains on the noise's
// crests and S runs in its troughs. The loop's entry was fixed at the first chain's start;
// where that start lay on a crest hemmed in by the next one, no touch, link or search left
// it, and the plan cut nothing (every later chain was skipped as unreachable from there).
// Now, where no link leaves the chain it entered at, the loop is entered again at the next
// chain (docs/planner.md, Entering a loop). Seed 10 also cuts an S branch with sub-branches
// whose heading crosses +-pi: its kappa column was 2pi/ds there before (kerf check failed).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <set>

#include "check/check.hpp"
#include "planner/section_planner.hpp"
#include "time_and_check.hpp"
#include "timing/timing.hpp"

using namespace kerf;

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// `vertices` points round a three-lobed 500 mm blob, offset by noise of +-0.5 mm that is
// smooth between `knots` random values, so the shape does not change with the density.
geometry::Polyline noisy_blob(size_t vertices, size_t knots, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> noise(-0.5, 0.5);
  std::vector<double> knot(knots);
  for (double& k : knot) k = noise(rng);
  geometry::Polyline ring;
  for (size_t i = 0; i < vertices; ++i) {
    const double t = kTwoPi * static_cast<double>(i) / static_cast<double>(vertices);
    const double f = t / kTwoPi * static_cast<double>(knots);
    const size_t j = static_cast<size_t>(f) % knots;
    const double w = f - std::floor(f), s = w * w * (3.0 - 2.0 * w);
    const double blob = 500.0 * (1.0 + 0.12 * std::cos(3 * t) + 0.05 * std::sin(5 * t));
    const double r = blob + (1 - s) * knot[j] + s * knot[(j + 1) % knots];
    ring.push_back({r * std::cos(t), r * std::sin(t)});
  }
  return ring;
}

double outline_length(const geometry::Outline& outline) {
  double mm = 0.0;
  for (const geometry::Loop& l : outline.loops)
    for (size_t i = 0; i < l.points.size(); ++i)
      mm += geometry::distance(l.points[i], l.points[(i + 1) % l.points.size()]);
  return mm;
}

}  // namespace

// Drawings that cut nothing before (0 of ~150 C sections). Seed 9 at 10000 vertices is the
// case for "no link left the entry's chain" rather than "the start cut nothing": its entry
// chain cuts one C touch (6 mm) and no link leaves it. Now 34 to 38 % of the C sections are
// cut in each (the rest lie on crests no Rmin path reaches, reported unreachable).
struct Drawing {
  size_t vertices;
  unsigned seed;
};

TEST(NoisyStart, CSectionsAreCutWhereverTheEntryIsHemmedIn) {
  for (const Drawing d : {Drawing{3000, 8}, Drawing{3000, 9}, Drawing{3000, 10}, Drawing{10000, 9}}) {
    SCOPED_TRACE(testing::Message() << d.vertices << " vertices, seed " << d.seed);
    const geometry::Outline outline = geometry::build_outline({{noisy_blob(d.vertices, 1000, d.seed), "noisy"}}, {});
    const planner::Plan plan = planner::SectionPlanner(planner::PlannerConfig{}).solve(outline);
    std::set<int> c_sections, c_cut;
    for (const planner::Section& s : plan.sections)
      if (s.type == planner::SectionType::C) c_sections.insert(s.id);
    for (const planner::PathRun& r : plan.path)
      if (r.kind == planner::MoveKind::C && r.length() > 0) c_cut.insert(r.section);
    ASSERT_GT(c_sections.size(), 100u);  // the noise makes C chains, or this tests nothing
    // A quarter: well below the 34 % measured, far above the 0 before.
    EXPECT_GE(4 * c_cut.size(), c_sections.size()) << c_cut.size() << " of " << c_sections.size() << " C sections cut";
    EXPECT_GT(plan.cutting_length(), 10.0 * outline_length(outline));  // S branches included
    const check::CheckReport r = test::time_and_check(plan, outline, "noisy");
    EXPECT_TRUE(r.ok()) << (r.violations.empty() ? "" : r.violations.front().message);
  }
}
