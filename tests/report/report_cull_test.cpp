// A map view that shows only a part of the drawing (a part's page, a detail, an inset) skips
// what lies off it (exporters/report_map.hpp, MapBounds) and the segments of a line that do:
// the view must look the same, pixel for pixel up to Cairo's row sampling (below), as when
// everything is drawn and clipped, and its labels must go to the same
// places (the ink grid they avoid is the same). And strokes keep only the points the line
// needs (exporters/report_cairo.hpp, flatten): within kFlatness of every point.
#include <cairo.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "exporters/report_cairo.hpp"
#include "exporters/report_map.hpp"
#include "report_support.hpp"

namespace kerf::test {
namespace {

namespace d = exporters::detail;

// The most an antialiased pixel's channel changes when Cairo samples its row differently.
constexpr int kRowSamplingLevels = 24;

struct Drawn {
  std::vector<unsigned char> pixels;  // the map area, at 2 px per pt
  std::vector<exporters::ReportBox> labels;
  size_t dropped = 0;
  std::vector<int> ink;  // the ink grid's cost of every 3 pt cell
};

Drawn draw_view(const ReportInput& in, const geometry::BBox& frame, bool cull) {
  const d::Rect area = d::map_area();
  const d::Xform t = d::fit(frame, area);
  constexpr double kZoom = 2.0;
  cairo_surface_t* surface = cairo_image_surface_create(
      CAIRO_FORMAT_RGB24, static_cast<int>(d::kPageWidth * kZoom), static_cast<int>(d::kPageHeight * kZoom));
  cairo_t* cr = cairo_create(surface);
  cairo_scale(cr, kZoom, kZoom);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_rectangle(cr, area.x, area.y, area.w, area.h);
  cairo_clip(cr);
  d::InkGrid grid(area);
  const d::MapBounds bounds = d::map_bounds(in);
  d::MapPainter painter(cr, in, t, grid, area, cull ? &bounds : nullptr);
  exporters::ReportPlacement placement;
  painter.record_into(&placement);
  painter.draw();
  cairo_surface_flush(surface);
  Drawn out;
  const unsigned char* data = cairo_image_surface_get_data(surface);
  out.pixels.assign(data, data + static_cast<size_t>(cairo_image_surface_get_stride(surface)) *
                                     static_cast<size_t>(cairo_image_surface_get_height(surface)));
  cairo_destroy(cr);
  cairo_surface_destroy(surface);
  out.labels = placement.labels;
  out.dropped = placement.dropped;
  for (double y = area.y + 1.0; y < area.y + area.h - 3.0; y += 3.0)
    for (double x = area.x + 1.0; x < area.x + area.w - 3.0; x += 3.0) out.ink.push_back(grid.cost({x, y, 0.5, 0.5}));
  return out;
}

void expect_same_view(const ReportInput& in, const geometry::BBox& frame, const std::string& what) {
  const Drawn all = draw_view(in, frame, false);
  const Drawn culled = draw_view(in, frame, true);
  ASSERT_EQ(all.pixels.size(), culled.pixels.size());
  // Cairo's rasteriser samples a whole pixel row finer where any edge of the path begins or
  // ends in it: a line broken off the view (stroke_line_within) moves a few such rows, and
  // their antialiased pixels change by a few levels (14 of 255 at most here). Anything drawn
  // or left out differs by far more.
  size_t differ = 0, much = 0;
  for (size_t i = 0; i < all.pixels.size(); ++i) {
    const int d = std::abs(static_cast<int>(all.pixels[i]) - static_cast<int>(culled.pixels[i]));
    differ += d > 0;
    much += d > kRowSamplingLevels;
  }
  EXPECT_EQ(much, 0u) << what << ": bytes of the raster differ by more than antialiasing";
  EXPECT_LE(differ, all.pixels.size() / 10000) << what << ": too many bytes of the raster differ";
  EXPECT_EQ(all.ink, culled.ink) << what << ": the ink grid differs";
  EXPECT_EQ(all.dropped, culled.dropped) << what;
  ASSERT_EQ(all.labels.size(), culled.labels.size()) << what;
  for (size_t i = 0; i < all.labels.size(); ++i) {
    EXPECT_EQ(all.labels[i].x, culled.labels[i].x) << what << ": label " << i;
    EXPECT_EQ(all.labels[i].y, culled.labels[i].y) << what << ": label " << i;
  }
}

geometry::BBox box(double x0, double y0, double x1, double y1) {
  geometry::BBox b;
  b.add(Point{x0, y0});
  b.add(Point{x1, y1});
  return b;
}

// Frames that cut through the square's sides, the link and the reverse run, and one off the
// drawing altogether.
TEST(ReportCull, ZoomedFramesDrawTheSameAsDrawingEverything) {
  const ReportInput in = synthetic_input();
  expect_same_view(in, box(70, 70, 130, 130), "top right corner");
  expect_same_view(in, box(-45, 30, 5, 70), "the link");
  expect_same_view(in, box(20, 85, 60, 115), "the reverse run");
  expect_same_view(in, box(35, 35, 65, 65), "the hole");
  expect_same_view(in, box(500, 500, 600, 600), "nothing");
}

// A sample with several parts, each part's frame as its PDF page frames it, and quarters.
TEST(ReportCull, PartPageDrawsTheSameAsDrawingEverything) {
  const RealPlan p = plan_sample("plate_holes.dxf");
  const ReportInput& in = p.input;
  ASSERT_GE(in.loops.size(), 2u);
  for (size_t i = 0; i < in.loops.size(); ++i) {
    geometry::BBox b;
    d::add_points(b, in.loops[i].points);
    const double pad = 0.08 * std::max(b.width(), b.height());
    expect_same_view(in, box(b.xmin - pad, b.ymin - pad, b.xmax + pad, b.ymax + pad), "loop " + std::to_string(i));
  }
  const geometry::BBox all = d::everything(in);
  const double mx = 0.5 * (all.xmin + all.xmax), my = 0.5 * (all.ymin + all.ymax);
  expect_same_view(in, box(all.xmin, all.ymin, mx, my), "lower left quarter");
  expect_same_view(in, box(mx, my, all.xmax, all.ymax), "upper right quarter");
}

// The raster of `page` dashed (on 1, off 2.5, as the pilot leads) through the clip `view`, at
// 2 px per pt, drawn whole (stroke_line) or cut to the view grown by 24 pt.
std::vector<unsigned char> dashed_view(const Polyline& page, const d::Rect& view, bool cut) {
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 400, 400);
  cairo_t* cr = cairo_create(surface);
  cairo_scale(cr, 2.0, 2.0);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_rectangle(cr, view.x, view.y, view.w, view.h);
  cairo_clip(cr);
  d::dashes(cr, 1.0, 2.5);
  const d::Rect keep{view.x - 24.0, view.y - 24.0, view.w + 48.0, view.h + 48.0};
  if (cut) d::stroke_line_within(cr, page, keep, d::kPilot, 0.9);
  else d::stroke_line(cr, page, d::kPilot, 0.9);
  cairo_surface_flush(surface);
  const unsigned char* data = cairo_image_surface_get_data(surface);
  std::vector<unsigned char> out(data, data + static_cast<size_t>(cairo_image_surface_get_stride(surface)) * 400u);
  cairo_destroy(cr);
  cairo_surface_destroy(surface);
  return out;
}

// A dashed line is cut to the view with the dash offset it has there: the same dashes show.
// Lines that cross the view, leave and come back, begin and end inside it, and a zigzag of
// many segments whose lengths add up before the view.
TEST(ReportCull, DashedLinesCutToTheViewKeepTheirDashes) {
  const d::Rect view{50.0, 50.0, 100.0, 100.0};
  std::vector<std::pair<std::string, Polyline>> lines{
      {"a long lead across", {{-3000.0, 75.0}, {3000.0, 120.0}}},
      {"a lead ending inside", {{100.0, -2000.0}, {110.0, 90.0}}},
      {"out and back in", {{0.0, 60.0}, {400.0, 70.0}, {400.0, 130.0}, {-200.0, 140.0}}},
      {"inside only", {{60.0, 60.0}, {140.0, 140.0}}}};
  Polyline zigzag;
  for (int i = 0; i <= 2000; ++i) zigzag.push_back({-1500.0 + 1.7 * i, 100.0 + (i % 2 == 0 ? 0.0 : 3.0)});
  lines.push_back({"a zigzag", zigzag});
  for (const auto& [what, page] : lines) {
    const auto whole = dashed_view(page, view, false), cut = dashed_view(page, view, true);
    size_t differ = 0, much = 0, ink = 0;
    for (size_t i = 0; i < whole.size(); ++i) {
      const int diff = std::abs(static_cast<int>(whole[i]) - static_cast<int>(cut[i]));
      differ += diff > 0;
      much += diff > kRowSamplingLevels;
      ink += whole[i] < 255;
    }
    EXPECT_GT(ink, 100u) << what;  // something shows
    EXPECT_EQ(much, 0u) << what << ": dashes moved";
    // Cairo measures the length before the view on its fixed-point points, the cut on doubles:
    // over the zigzag's 880 segments the dashes shift by hundredths of a pixel (91 bytes of
    // 160 000 differ, by a few levels); a dash out of place differs in hundreds, by 255.
    EXPECT_LE(differ, whole.size() / 1000) << what << ": too many bytes of the raster differ";
  }
}

double distance_to_segment(Point p, Point a, Point b) {
  const Point d = b - a;
  const double len2 = geometry::dot(d, d);
  const double u = len2 > 0 ? std::clamp(geometry::dot(p - a, d) / len2, 0.0, 1.0) : 0.0;
  return geometry::distance(p, a + d * u);
}

// Every point of `pts` within kFlatness of the flattened line, where its order puts it; the
// flattened points a subsequence of pts with both ends, and `most` points at most.
void expect_flat(const Polyline& pts, size_t most, const std::string& what) {
  const Polyline page = d::flatten(pts);
  ASSERT_GE(page.size(), 2u) << what;
  EXPECT_EQ(page.front(), pts.front()) << what;
  EXPECT_EQ(page.back(), pts.back()) << what;
  EXPECT_LE(page.size(), most) << what;
  size_t j = 0;
  for (const Point& q : page) {
    while (j < pts.size() && pts[j] != q) ++j;
    ASSERT_LT(j, pts.size()) << what << ": a point that is not an input point, or out of order";
  }
  size_t seg = 0;
  for (const Point& p : pts) {
    while (seg + 2 < page.size() && p == page[seg + 1]) ++seg;
    EXPECT_LE(distance_to_segment(p, page[seg], page[seg + 1]), d::kFlatness + 1e-12) << what;
  }
}

TEST(ReportPage, FlatteningKeepsTheLineWithinItsTolerance) {
  Polyline line, arc, corner, fold, teeth;
  for (int i = 0; i <= 400; ++i) line.push_back({0.5 * i, 0.25 * i});
  expect_flat(line, 2, "a straight line");
  for (int i = 0; i <= 300; ++i) {  // radius 100 pt, 0.5 pt steps: a sagitta of 0.01 pt spans 2.8 pt
    const double a = 0.005 * i;
    arc.push_back({100.0 * std::cos(a), 100.0 * std::sin(a)});
  }
  expect_flat(arc, 120, "an arc");
  for (int i = 0; i <= 100; ++i) corner.push_back({0.5 * i, 0.0});
  for (int i = 1; i <= 100; ++i) corner.push_back({50.0, 0.5 * i});
  expect_flat(corner, 3, "a corner");
  for (int i = 0; i <= 100; ++i) fold.push_back({0.5 * i, 0.0});
  for (int i = 1; i <= 60; ++i) fold.push_back({50.0 - 0.5 * i, 0.0});  // back along itself
  expect_flat(fold, 3, "a line that folds back");
  for (int i = 0; i <= 400; ++i) teeth.push_back({0.5 * i, i % 2 == 0 ? 0.0 : 0.02});  // twice the tolerance
  expect_flat(teeth, 401, "teeth");
}

}  // namespace
}  // namespace kerf::test
