// The diff plot's pixels: the logged path is drawn in the colour of its error on the scale,
// the three surfaces come out, and the file is written whole.
#include <gtest/gtest.h>

#include <cairo.h>

#include <cmath>
#include <cstring>
#include <fstream>

#include "diff/figures.hpp"
#include "diff/output.hpp"
#include "exporters/diff_plot.hpp"
#include "tests/diff/synthetic.hpp"
#include "tests/support/tolerances.hpp"

namespace {

namespace td = kerf::test::diff;
using kerf::exporters::DiffPlotFormat;

struct Png {
  int width = 0, height = 0;
  std::vector<uint32_t> pixels;  // 0x00RRGGBB
};

struct Reader {
  const std::string* bytes;
  size_t at = 0;
};

cairo_status_t read_bytes(void* closure, unsigned char* data, unsigned int length) {
  auto* r = static_cast<Reader*>(closure);
  if (r->at + length > r->bytes->size()) return CAIRO_STATUS_READ_ERROR;
  std::memcpy(data, r->bytes->data() + r->at, length);
  r->at += length;
  return CAIRO_STATUS_SUCCESS;
}

Png decode(const std::string& bytes) {
  Reader reader{&bytes};
  cairo_surface_t* s = cairo_image_surface_create_from_png_stream(read_bytes, &reader);
  Png png;
  if (cairo_surface_status(s) == CAIRO_STATUS_SUCCESS) {
    png.width = cairo_image_surface_get_width(s);
    png.height = cairo_image_surface_get_height(s);
    const int stride = cairo_image_surface_get_stride(s);
    const unsigned char* data = cairo_image_surface_get_data(s);
    for (int y = 0; y < png.height; ++y)
      for (int x = 0; x < png.width; ++x)
        png.pixels.push_back(reinterpret_cast<const uint32_t*>(data + y * stride)[x] & 0xFFFFFF);
  }
  cairo_surface_destroy(s);
  return png;
}

// Pixels of the map within kReportColourLevels of a colour (anti-aliasing blends line edges).
size_t count(const Png& png, kerf::exporters::PlotColour c) {
  const auto map = kerf::exporters::diff_map_area();
  constexpr double k = kerf::exporters::kDiffPngPixelsPerPoint;
  size_t n = 0;
  for (size_t i = 0; i < png.pixels.size(); ++i) {
    const double x = static_cast<double>(i % static_cast<size_t>(png.width)) / k;
    const double y = static_cast<double>(i / static_cast<size_t>(png.width)) / k;
    if (x < map.x || x > map.x + map.w || y < map.y || y > map.y + map.h) continue;
    const uint32_t p = png.pixels[i];
    const int r = static_cast<int>((p >> 16) & 0xFF), g = static_cast<int>((p >> 8) & 0xFF), b = static_cast<int>(p & 0xFF);
    if (std::abs(r - c.r) <= kerf::test::kReportColourLevels && std::abs(g - c.g) <= kerf::test::kReportColourLevels &&
        std::abs(b - c.b) <= kerf::test::kReportColourLevels)
      ++n;
  }
  return n;
}

// A circle of radius 120 mm whose log drifts outwards from 0 to `peak` mm over the lap.
struct Drift {
  kerf::formats::Trajectory traj;
  kerf::diff::Log log;
  explicit Drift(double peak) {
    traj = td::plan_along(td::circle(120.0), 0.0, 2.0 * M_PI, 26.6, 0.05);
    log.path = "drift.truth.csv";
    log.kind = kerf::diff::LogKind::Truth;
    const double end = traj.rows.back().t;
    for (double t = 0.0; t <= end; t += 0.02) {
      const td::Pose p = td::plan_pose(traj, t);
      const double e = peak * t / end;
      kerf::diff::LogRow r;
      r.t = t;
      r.x = p.x + std::sin(p.theta) * e;
      r.y = p.y - std::cos(p.theta) * e;
      r.theta = p.theta;
      r.ul_cmd = r.ur_cmd = 26.6;
      r.ul_actual = 26.0;
      r.ur_actual = 27.0;
      log.rows.push_back(r);
    }
  }
};

TEST(DiffPlot, ThePathHasTheColoursOfItsErrors) {
  const Drift d(3.0);
  const kerf::diff::PlanPath plan(d.traj, "drift.traj.csv");
  const auto result = kerf::diff::diff(plan, d.log);
  const auto source = kerf::diff::source_of(plan, "drift.traj.csv", d.log);
  const Png png = decode(kerf::exporters::render_diff_plot({plan, d.log, result, source}, DiffPlotFormat::Png));
  ASSERT_EQ(png.width, static_cast<int>(std::lround(841.89 * kerf::exporters::kDiffPngPixelsPerPoint)));
  const double scale = kerf::exporters::diff_error_scale(result.overall.cross_track.max);
  EXPECT_DOUBLE_EQ(scale, 3.0);
  // The path runs through the whole scale, so its low, middle and high colours all show.
  for (const double mm : {0.1, 1.5, 2.9})
    EXPECT_GT(count(png, kerf::exporters::diff_error_colour(mm, scale)), 100u) << mm << " mm";
}

TEST(DiffPlot, OneErrorOneColour) {
  // A constant 2 mm error is the top of a 2 mm scale: no pixel of the map in the ramp's low end.
  Drift d(0.0);
  for (auto& r : d.log.rows) {
    const double k = 122.0 / std::hypot(r.x, r.y);
    r.x *= k;
    r.y *= k;
  }
  const kerf::diff::PlanPath plan(d.traj, "c.traj.csv");
  const auto result = kerf::diff::diff(plan, d.log);
  const auto source = kerf::diff::source_of(plan, "c.traj.csv", d.log);
  const Png png = decode(kerf::exporters::render_diff_plot({plan, d.log, result, source}, DiffPlotFormat::Png));
  const double scale = kerf::exporters::diff_error_scale(result.overall.cross_track.max);
  const size_t top = count(png, kerf::exporters::diff_error_colour(2.0, scale));
  const size_t low = count(png, kerf::exporters::diff_error_colour(0.0, scale));
  EXPECT_GT(top, 1000u);
  EXPECT_EQ(low, 0u);
}

TEST(DiffPlot, FormatsByExtension) {
  using kerf::exporters::diff_plot_format;
  EXPECT_EQ(diff_plot_format("a/b.SVG"), DiffPlotFormat::Svg);
  EXPECT_EQ(diff_plot_format("b.pdf"), DiffPlotFormat::Pdf);
  EXPECT_EQ(diff_plot_format("b.png"), DiffPlotFormat::Png);
  EXPECT_FALSE(diff_plot_format("b.gif").has_value());
  EXPECT_FALSE(diff_plot_format("a.svg/b").has_value());
  EXPECT_FALSE(diff_plot_format("noext").has_value());
}

TEST(DiffPlot, WrittenWholeInEachFormat) {
  const Drift d(1.0);
  const kerf::diff::PlanPath plan(d.traj, "d.traj.csv");
  const auto result = kerf::diff::diff(plan, d.log);
  const auto source = kerf::diff::source_of(plan, "d.traj.csv", d.log);
  const td::TempDir dir("plot");
  const std::pair<const char*, const char*> files[] = {{"d.svg", "<?xml"}, {"d.pdf", "%PDF-"}, {"d.png", "\x89PNG"}};
  for (const auto& [name, magic] : files) {
    const std::string path = (dir / name).string();
    kerf::exporters::write_diff_plot(path, {plan, d.log, result, source});
    std::ifstream in(path, std::ios::binary);
    const std::string bytes{std::istreambuf_iterator<char>(in), {}};
    EXPECT_EQ(bytes.rfind(magic, 0), 0u) << name;
    EXPECT_GT(bytes.size(), 1000u) << name;
  }
  EXPECT_NE(kerf::exporters::render_diff_plot({plan, d.log, result, source}, DiffPlotFormat::Svg).find("</svg>"),
            std::string::npos);
  EXPECT_THROW(kerf::exporters::write_diff_plot((dir / "d.gif").string(), {plan, d.log, result, source}),
               std::invalid_argument);
}

}  // namespace
