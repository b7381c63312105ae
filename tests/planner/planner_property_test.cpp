// The planner's output passes the independent checker on hundreds of random drawings: every
// stretch is either cut or reported unreachable, and no row breaks the blade's rules.
#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>

#include "check/check.hpp"
#include "planner/section_planner.hpp"
#include "random_shapes.hpp"
#include "time_and_check.hpp"
#include "timing/timing.hpp"

using namespace kerf;

namespace {

std::string summary(const check::CheckReport& r) {
  std::ostringstream s;
  for (const auto& v : r.violations) {
    s << "  " << check::name(v.kind) << ": " << v.message << " at t=" << v.t << " (" << v.x << ", " << v.y
      << ")\n";
    if (s.tellp() > 2000) break;
  }
  return s.str();
}

double unreachable_mm(const planner::Plan& plan) {
  double mm = 0.0;
  for (const auto& u : plan.unreachable) mm += u.length;
  return mm;
}

check::CheckReport plan_and_check(const geometry::Outline& outline, double rmin, planner::Plan* out = nullptr,
                                  planner::PilotHoles pilot_holes = planner::PilotHoles::Report) {
  planner::PlannerConfig cfg;
  cfg.rmin = rmin;
  if (const char* k = std::getenv("KERF_RANDOM_KERF")) cfg.kerf = std::strtod(k, nullptr);
  cfg.pilot_holes = pilot_holes;
  const planner::Plan plan = planner::SectionPlanner(cfg).solve(outline);
  if (out) *out = plan;
  return test::time_and_check(plan, outline, "random");
}

class RandomShapes : public ::testing::TestWithParam<unsigned> {};

TEST_P(RandomShapes, PlanPassesIndependentCheck) {
  const unsigned seed = GetParam();
  const test::RandomShape shape = test::random_shape(seed);
  const geometry::Outline outline = geometry::build_outline(shape.loops, {});
  // Three blades: the paper's, a tighter one, and a much looser one.
  double rmin = seed % 3 == 0 ? 127.0 : (seed % 3 == 1 ? 40.0 : 300.0);
  if (const char* r = std::getenv("KERF_RANDOM_RMIN")) rmin = std::strtod(r, nullptr);
  planner::Plan plan;
  const check::CheckReport r = plan_and_check(outline, rmin, &plan);
  EXPECT_TRUE(r.ok()) << shape.name << " rmin=" << rmin << "\n" << summary(r);
  // Unreachable stretches are exactly what the plan says: coverage of the rest is full.
  EXPECT_EQ(plan.unreachable.empty(), plan.status == planner::PlanStatus::Complete);
  // With --pilot-holes auto (every other incomplete drawing, to keep the test short): still
  // valid, and never less cut, since pilot-hole cuts only add to the same plan.
  if (plan.status == planner::PlanStatus::Incomplete && seed % 2 == 0) {
    planner::Plan with_holes;
    const check::CheckReport ra = plan_and_check(outline, rmin, &with_holes, planner::PilotHoles::Auto);
    EXPECT_TRUE(ra.ok()) << shape.name << " rmin=" << rmin << " --pilot-holes auto\n" << summary(ra);
    EXPECT_LE(unreachable_mm(with_holes), unreachable_mm(plan) + 1e-9) << shape.name << " rmin=" << rmin;
    for (const auto& h : with_holes.pilot_holes) EXPECT_TRUE(h.used);
  }
}

// For a longer search on a quiet machine: KERF_RANDOM_SEEDS=N runs N drawings instead of 210,
// KERF_RANDOM_RMIN=MM plans them all with one blade, KERF_RANDOM_KERF=MM with a kerf width.
unsigned seed_count() {
  const char* n = std::getenv("KERF_RANDOM_SEEDS");
  return n ? static_cast<unsigned>(std::strtoul(n, nullptr, 10)) : 210u;
}

INSTANTIATE_TEST_SUITE_P(Planner, RandomShapes, ::testing::Range(0u, seed_count()));

}  // namespace
