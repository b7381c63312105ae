#include "geometry/outline.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "geometry/ring.hpp"
#include "tests/support/rect.hpp"

using namespace kerf::geometry;

using kerf::test::rect;

TEST(Outline, NestsAndOrientsByDepth) {
  // Plate with two holes, and an island inside the first hole; all drawn clockwise.
  std::vector<SourceLoop> loops{{rect(20, 20, 40, 40, false), "hole A"},
                                {rect(0, 0, 200, 100, false), "plate"},
                                {rect(25, 25, 35, 35, false), "island"},
                                {rect(100, 20, 150, 80, false), "hole B"}};
  const Outline o = build_outline(loops, {});
  ASSERT_EQ(o.loops.size(), 4u);
  ASSERT_EQ(o.parts.size(), 2u);
  EXPECT_EQ(o.loops[1].depth, 0);
  EXPECT_EQ(o.loops[0].depth, 1);
  EXPECT_EQ(o.loops[2].depth, 2);
  EXPECT_EQ(o.loops[0].parent, 1);
  EXPECT_EQ(o.loops[2].parent, 0);
  for (const Loop& l : o.loops) EXPECT_EQ(signed_area(l.points) > 0, !l.is_hole()) << l.origin;
  EXPECT_EQ(o.parts[0].outer, 1);
  EXPECT_EQ(o.parts[0].holes, (std::vector<int>{0, 3}));
  EXPECT_EQ(o.parts[1].outer, 2);
  EXPECT_TRUE(o.parts[1].holes.empty());
}

TEST(Outline, RemovesDuplicatePoints) {
  std::vector<SourceLoop> loops{{{{0, 0}, {0, 0}, {10, 0}, {10, 10}, {10, 10}, {0, 10}, {0, 0}}, "dups"}};
  const Outline o = build_outline(loops, {});
  EXPECT_EQ(o.loops[0].points.size(), 4u);
}

TEST(Outline, SelfIntersectionNamesLoopAndPoint) {
  std::vector<SourceLoop> loops{{{{0, 0}, {10, 10}, {10, 0}, {0, 10}}, "bow tie"}};
  try {
    build_outline(loops, {});
    FAIL() << "expected GeometryError";
  } catch (const GeometryError& e) {
    EXPECT_NEAR(e.at().x, 5, 1e-9);
    EXPECT_NEAR(e.at().y, 5, 1e-9);
    EXPECT_NE(e.where().find("bow tie"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("intersects itself"), std::string::npos);
  }
}

TEST(Outline, CrossingLoopsAreAnError) {
  std::vector<SourceLoop> loops{{rect(0, 0, 10, 10), "a"}, {rect(5, 5, 15, 15), "b"}};
  EXPECT_THROW(build_outline(loops, {}), GeometryError);
}

TEST(Outline, RejectsNonFiniteAndAbsurdCoordinates) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(build_outline({{{{0, 0}, {nan, 0}, {1, 1}}, "nan"}}, {}), GeometryError);
  EXPECT_THROW(build_outline({{{{0, 0}, {1e12, 0}, {1, 1}}, "far"}}, {}), GeometryError);
}

TEST(Outline, RejectsDegenerateLoops) {
  EXPECT_THROW(build_outline({{{{0, 0}, {10, 0}, {20, 0}}, "flat"}}, {}), GeometryError);
  EXPECT_THROW(build_outline({{{{0, 0}, {10, 0}}, "two points"}}, {}), GeometryError);
}
