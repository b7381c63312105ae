// Each section solver on small hand-made curves whose answer is known: closure, the C, I
// and S solvers, chains and the order of chains, and the link kinds' file strings.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry/flatten.hpp"
#include "planner/c_section.hpp"
#include "planner/chains.hpp"
#include "planner/order.hpp"
#include "planner/s_section.hpp"
#include "planner/section_planner.hpp"
#include "planner/sections.hpp"

using namespace kerf;
using geometry::Point;
using geometry::Pose;

namespace {

constexpr double kPi = std::numbers::pi;

struct LoopFixture {
  geometry::Outline outline;
  planner::PlannerConfig cfg;
  planner::WasteMap waste;
  planner::Curve curve;
  planner::LoopSections sections;

  explicit LoopFixture(const geometry::Polyline& ring, const planner::PlannerConfig& c = {})
      : outline(geometry::build_outline({{ring, "test"}}, {})),
        cfg(c),
        waste(outline, cfg.waste_tol),
        curve(outline.loops[0].points, cfg.waste_tol, 0.5 * cfg.coverage_tol, cfg.corner_angle),
        sections(planner::make_sections(curve, waste, cfg, false)) {}
};

// A 600 x 600 plate with a 60 mm slot 300 mm deep cut into its bottom edge.
geometry::Polyline slotted_plate() {
  return {{0, 0}, {270, 0}, {270, 300}, {330, 300}, {330, 0}, {600, 0}, {600, 600}, {0, 600}};
}

// A 600 x 400 plate with a V notch 200 mm deep and 60 mm wide at the mouth in its top edge.
geometry::Polyline notched_plate() { return {{0, 0}, {600, 0}, {600, 400}, {330, 400}, {300, 200}, {270, 400}, {0, 400}}; }

double distance_to_segment(Point q, Point a, Point b) {
  const Point d = b - a;
  const double len2 = geometry::dot(d, d);
  const double u = len2 > 0 ? std::clamp(geometry::dot(q - a, d) / len2, 0.0, 1.0) : 0.0;
  return geometry::distance(q, a + u * d);
}

}  // namespace

TEST(Closure, SlotFloorIsOffTheClosureAndTheOutsideOn) {
  const LoopFixture f(slotted_plate());
  int inside = 0, outside = 0;
  for (const planner::Sample& s : f.sections.samples) {
    if (s.p.x > 275 && s.p.x < 325 && s.p.y > 100 && s.p.y < 301) {  // deep in the 60 mm slot: no 2*Rmin disc fits
      EXPECT_FALSE(s.on_closure) << s.p.x << ", " << s.p.y;
      ++inside;
    }
    if (s.p.y > 599 && s.p.x > 100 && s.p.x < 500) {  // the top edge faces open waste
      EXPECT_TRUE(s.on_closure) << s.p.x << ", " << s.p.y;
      // The disc touches the curve there and lies in waste, on the right of the heading.
      EXPECT_NEAR(geometry::distance(s.disc_centre, s.p), 2.0 * f.cfg.rmin, 1e-9);
      EXPECT_GT(s.disc_centre.y, 600.0);
      ++outside;
    }
  }
  EXPECT_GT(inside, 10);
  EXPECT_GT(outside, 10);
}

TEST(Closure, HoleTooSmallForTheDiscHasNoClosure) {
  // A hole of radius 200 < 2 Rmin: no disc of radius 254 fits in it.
  planner::PlannerConfig cfg;
  geometry::Polyline outer{{-400, -400}, {400, -400}, {400, 400}, {-400, 400}};
  geometry::Polyline hole = geometry::flatten_arc({0, 0}, 200, 0, -2 * kPi, 0.01);
  hole.pop_back();
  const geometry::Outline o = geometry::build_outline({{outer, "plate"}, {hole, "hole"}}, {});
  const planner::WasteMap waste(o, cfg.waste_tol);
  const int h = o.loops[0].is_hole() ? 0 : 1;
  const planner::Curve curve(o.loops[static_cast<size_t>(h)].points, cfg.waste_tol, 0.5 * cfg.coverage_tol,
                             cfg.corner_angle);
  const planner::LoopSections secs = planner::make_sections(curve, waste, cfg, true);
  for (const planner::Sample& s : secs.samples) EXPECT_FALSE(s.on_closure);
}

TEST(CSection, TouchesCoverTheArcWithinTheTolerance) {
  // A disc of radius 50 < Rmin: all C. Its samples, cut counter-clockwise, are covered by the
  // touches; every touch is straight, along the curve's heading, and stays in waste.
  planner::PlannerConfig cfg;
  geometry::Polyline ring = geometry::flatten_arc({0, 0}, 50, 0, 2 * kPi, 0.01);
  ring.pop_back();
  const LoopFixture f(ring, cfg);
  ASSERT_EQ(f.sections.runs.size(), 1u);
  ASSERT_EQ(f.sections.runs[0].type, planner::SectionType::C);
  const std::vector<planner::Sample> run(f.sections.samples.begin(), f.sections.samples.end());
  const double cover = 0.8 * cfg.coverage_tol;
  const auto touches =
      planner::c_section_touches(run, 1, planner::leaving_pose(run.front(), 1), f.waste, cover, 3.0 * f.sections.step);
  ASSERT_FALSE(touches.empty());
  for (const planner::Touch& t : touches) {
    EXPECT_FALSE(t.corner);
    EXPECT_NEAR(t.entry.theta, t.exit.theta, 1e-12);
    EXPECT_TRUE(f.waste.segment_in_waste(t.entry.p, t.exit.p));
    const Point mid = 0.5 * (t.entry.p + t.exit.p);
    EXPECT_NEAR(geometry::distance(mid, {0, 0}), 50.0, cover);
  }
  for (const planner::Sample& s : run) {
    double nearest = INFINITY;
    for (const planner::Touch& t : touches) nearest = std::min(nearest, distance_to_segment(s.p, t.entry.p, t.exit.p));
    EXPECT_LE(nearest, cover + 1e-9) << s.s;
  }
}

TEST(CSection, CornerIsTouchedExactlyAlongBothEdges) {
  planner::Sample corner;
  corner.p = {10, 20};
  corner.corner = true;
  corner.theta_in = 0.0;
  corner.theta_out = kPi / 2;
  const LoopFixture f(slotted_plate());
  const auto touches = planner::c_section_touches({corner}, 1, Pose{{0, 0}, 0.0}, f.waste, 0.2, 3.0);
  ASSERT_EQ(touches.size(), 1u);
  EXPECT_TRUE(touches[0].corner);
  EXPECT_EQ(touches[0].entry.p, corner.p);
  EXPECT_EQ(touches[0].exit.p, corner.p);
  EXPECT_DOUBLE_EQ(touches[0].entry.theta, 0.0);      // arriving along the first edge
  EXPECT_DOUBLE_EQ(touches[0].exit.theta, kPi / 2);   // leaving along the second
}

TEST(SSection, TangentArcStartsTangentAndEndsOnThePoint) {
  const Pose from{{0, 0}, 0.3};
  for (Point to : {Point{100, 60}, Point{80, -20}, Point{50, 15.46}}) {
    const auto arc = planner::tangent_arc(from, to, 127.0);
    if (!arc) {
      // Only when it would be tighter than Rmin.
      const Point d = to - from.p;
      const Point t{std::cos(from.theta), std::sin(from.theta)};
      EXPECT_GT(std::abs(2.0 * geometry::cross(t, d) / geometry::dot(d, d)) * 127.0, 1.0);
      continue;
    }
    EXPECT_LT(geometry::distance(arc->end.p, to), 1e-9);
    EXPECT_LT(geometry::distance(planner::pose_at(*arc, arc->length).p, to), 1e-6);
    if (arc->kind != planner::SegmentKind::Straight) {
      EXPECT_GE(arc->radius, 127.0 - 1e-9);
    }
  }
  EXPECT_FALSE(planner::tangent_arc(from, {-10, -5}, 127.0));  // behind the pose
}

TEST(SSection, NotchTipIsReachedExactlyFromTheSides) {
  const LoopFixture f(notched_plate());
  // The notch tip is a corner inside the closure: an S run. Anchors: poses along both sides
  // towards the tip, as tails would offer them.
  const auto& smp = f.sections.samples;
  size_t tip = smp.size();
  for (size_t k = 0; k < smp.size(); ++k)
    if (geometry::distance(smp[k].p, {300, 200}) < 1e-6) tip = k;
  ASSERT_LT(tip, smp.size());
  ASSERT_EQ(smp[tip].type, planner::SectionType::S);
  planner::SSectionInput in;
  in.curve = &f.curve;
  in.run = {smp[tip]};
  in.step = f.sections.step;
  std::vector<planner::BranchAnchor> anchors(2);
  for (size_t k = 0; k < smp.size(); ++k) {
    if (smp[k].p.y < 230 || smp[k].p.y > 399 || std::abs(smp[k].p.x - 300) > 31) continue;
    (smp[k].p.x > 300 ? anchors[0] : anchors[1]).poses.push_back(planner::leaving_pose(smp[k], smp[k].p.x > 300 ? 1 : -1));
  }
  ASSERT_FALSE(anchors[0].poses.empty());
  const auto branches = planner::plan_s_section(in, anchors, f.cfg, f.waste);
  ASSERT_FALSE(branches.empty());
  bool tip_reached = false;
  for (const auto& b : branches) {
    ASSERT_LT(b.anchor, anchors.size());
    ASSERT_LT(b.pos, anchors[b.anchor].poses.size());
    // A branch leaves from its anchor pose and stays in waste.
    EXPECT_LT(geometry::distance(b.branch.legs.front().start.p, anchors[b.anchor].poses[b.pos].p), 1e-9);
    for (const auto& leg : b.branch.legs) EXPECT_TRUE(f.waste.path_in_waste(leg));
    tip_reached |= geometry::distance(b.branch.legs.back().end.p, {300, 200}) < 1e-9;
  }
  EXPECT_TRUE(tip_reached);
}

TEST(ISection, SlotWallsAreEnteredAndReversedOut) {
  // The slot's walls are dead ends: each is followed in and retraced, never turned in; the
  // cut ends in the second one, where the blade is lifted instead of backing out. The first
  // wall is retraced in full, the second only back to the branch that reaches farthest from
  // its start, which is cut last: the plan ends at that branch's end, moving forwards.
  const planner::Plan plan = planner::SectionPlanner({}).solve(geometry::build_outline({{slotted_plate(), "slot"}}, {}));
  double into_slot = 0.0, out_of_slot = 0.0;
  for (const planner::PathRun& r : plan.path) {
    if (r.kind != planner::MoveKind::I) continue;
    (r.direction > 0 ? into_slot : out_of_slot) += r.length();
  }
  EXPECT_GT(into_slot, 2 * 280.0);
  EXPECT_GT(out_of_slot, 0.45 * into_slot);
  EXPECT_LT(out_of_slot, 0.95 * into_slot);
  ASSERT_FALSE(plan.path.empty());
  EXPECT_EQ(plan.path.back().kind, planner::MoveKind::S);
  EXPECT_GT(plan.path.back().direction, 0);
}

TEST(Chains, EverySampleOnceAndTailsStartOnTheClosure) {
  const LoopFixture f(slotted_plate());
  const planner::LoopChains lc = planner::make_chains(f.sections, 2.0 * f.cfg.rmin);
  ASSERT_FALSE(lc.s_runs.empty());
  ASSERT_EQ(lc.chains.size(), lc.s_runs.size());
  std::vector<int> seen(f.sections.samples.size(), 0);
  for (const auto& run : lc.s_runs)
    for (size_t k = run.first;; k = (k + 1) % seen.size()) {
      ++seen[k];
      EXPECT_EQ(f.sections.samples[k].type, planner::SectionType::S);
      if (k == run.last) break;
    }
  for (const planner::Chain& c : lc.chains) {
    for (size_t k : c.seq) {
      ++seen[k];
      EXPECT_NE(f.sections.samples[k].type, planner::SectionType::S);
    }
    if (!c.reachable) continue;
    EXPECT_TRUE(f.sections.samples[c.seq[c.ja]].on_closure);
    EXPECT_TRUE(f.sections.samples[c.seq[c.jb]].on_closure);
    // Tails run away from the middle: a backwards, b forwards, each ending at the chain's end.
    EXPECT_EQ(c.tail_a.dir, -1);
    EXPECT_EQ(c.tail_b.dir, 1);
    EXPECT_EQ(c.tail_a.samples.back(), c.seq.front());
    EXPECT_EQ(c.tail_b.samples.back(), c.seq.back());
    EXPECT_EQ(c.tail_a.samples[c.tail_a.junction], c.seq[c.ja]);
    EXPECT_EQ(c.tail_b.samples[c.tail_b.junction], c.seq[c.jb]);
  }
  for (size_t k = 0; k < seen.size(); ++k) EXPECT_EQ(seen[k], 1) << k;
}

TEST(Order, FirstChainForwardsThenNearestStart) {
  std::vector<planner::ChainStarts> starts(4);
  starts[0] = {true, {0, 0}, {50, 0}};
  starts[1] = {true, {500, 0}, {400, 0}};
  starts[2] = {false, {1, 0}, {1, 0}};  // unreachable: never visited
  starts[3] = {true, {30, 5}, {200, 0}};
  const auto order = planner::order_chains(starts);
  ASSERT_EQ(order.size(), 3u);
  EXPECT_EQ(order[0].chain, 0u);
  EXPECT_EQ(order[0].dir, 1);
  EXPECT_EQ(order[1].chain, 3u);  // (30, 5) is nearest (0, 0)
  EXPECT_EQ(order[1].dir, 1);
  EXPECT_EQ(order[2].chain, 1u);
  EXPECT_EQ(order[2].dir, -1);  // (400, 0) is nearer (30, 5) than (500, 0)
}

TEST(Links, KindStringsAreTheFileFormat) {
  using planner::LinkKind;
  EXPECT_STREQ(planner::to_string(LinkKind::Direct), "direct");
  EXPECT_STREQ(planner::to_string(LinkKind::Dubins), "dubins");
  EXPECT_STREQ(planner::to_string(LinkKind::DoubleDubins), "double_dubins");
  EXPECT_STREQ(planner::to_string(LinkKind::Search), "search");
  EXPECT_STREQ(planner::to_string(LinkKind::Travel), "travel");
  EXPECT_STREQ(planner::to_string(LinkKind::Pilot), "pilot");
}
