// A map view that shows only a part of the drawing (a part's page, a detail, an inset) skips
// what lies off it (exporters/report_map.hpp, MapBounds): the view must look the same, pixel
// for pixel, as when everything is drawn and clipped, and its labels must go to the same
// places (the ink grid they avoid is the same).
#include <cairo.h>
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "exporters/report_map.hpp"
#include "report_support.hpp"

namespace kerf::test {
namespace {

namespace d = exporters::detail;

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
  size_t differ = 0;
  for (size_t i = 0; i < all.pixels.size(); ++i) differ += all.pixels[i] != culled.pixels[i];
  EXPECT_EQ(differ, 0u) << what << ": bytes of the raster differ";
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

// Frames that cut through the square's sides, the link and the reverse run, so lines are
// stroked in pieces, and one off the drawing altogether.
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

}  // namespace
}  // namespace kerf::test
