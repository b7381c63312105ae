// Helpers of the report tests: synthetic report inputs, real plans of the samples, running
// poppler's tools, and reading their pixels back.
#pragma once

#include "tests/support/process.hpp"
#include "tests/support/temp_dir.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "exporters/report.hpp"
#include "formats/atomic_file.hpp"
#include "formats/profile.hpp"
#include "pipeline/pipeline.hpp"

namespace kerf::test {

namespace fs = std::filesystem;
using exporters::ReportInput;
using geometry::Point;
using geometry::Polyline;

using Command = kerf::test::ProcessResult;

inline Command run_command(const std::string& cmd) { return kerf::test::run_process(cmd); }

inline std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}


// An RGB raster with its origin at the page's top left.
struct Raster {
  int width = 0, height = 0;
  double px_per_pt = 1.0;
  std::vector<unsigned char> rgb;
  exporters::ReportColour at(int x, int y) const {
    const size_t i = 3 * (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x));
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

// Binary PPM (P6, maxval 255), as pdftoppm writes it.
inline std::optional<Raster> read_ppm(const std::string& path, double px_per_pt) {
  std::ifstream f(path, std::ios::binary);
  std::string magic;
  int w = 0, h = 0, maxval = 0;
  f >> magic >> w >> h >> maxval;
  if (magic != "P6" || w <= 0 || h <= 0 || maxval != 255) return std::nullopt;
  f.get();
  Raster r;
  r.width = w;
  r.height = h;
  r.px_per_pt = px_per_pt;
  r.rgb.resize(3 * static_cast<size_t>(w) * static_cast<size_t>(h));
  f.read(reinterpret_cast<char*>(r.rgb.data()), static_cast<std::streamsize>(r.rgb.size()));
  if (!f) return std::nullopt;
  return r;
}

// Page `page` of a PDF rasterised by poppler at `dpi`.
inline std::optional<Raster> rasterise_pdf(const std::string& pdf, int page, int dpi, const TempDir& dir) {
  const std::string prefix = dir.file("page" + std::to_string(page));
  const Command c = run_command("pdftoppm -r " + std::to_string(dpi) + " -f " + std::to_string(page) + " -l " +
                                std::to_string(page) + " -singlefile '" + pdf + "' '" + prefix + "'");
  if (c.status != 0) {
    ADD_FAILURE() << "pdftoppm failed: " << c.out;
    return std::nullopt;
  }
  return read_ppm(prefix + ".ppm", dpi / 72.0);
}

inline std::string pdf_text(const std::string& pdf, int first = 1, int last = 0) {
  std::string cmd = "pdftotext -f " + std::to_string(first);
  if (last > 0) cmd += " -l " + std::to_string(last);
  return run_command(cmd + " '" + pdf + "' -").out;
}

inline int pdf_pages(const std::string& pdf) {
  const std::string info = run_command("pdfinfo '" + pdf + "'").out;
  const size_t at = info.find("Pages:");
  return at == std::string::npos ? -1 : std::atoi(info.c_str() + at + 6);
}

inline bool close_to(exporters::ReportColour a, exporters::ReportColour b, int tol) {
  return std::abs(a.r - b.r) <= tol && std::abs(a.g - b.g) <= tol && std::abs(a.b - b.b) <= tol;
}

// Does colour c appear within `radius_pt` of page point p?
inline bool colour_near(const Raster& r, Point page_pt, exporters::ReportColour c, double radius_pt, int tol) {
  const int cx = static_cast<int>(std::lround(page_pt.x * r.px_per_pt));
  const int cy = static_cast<int>(std::lround(page_pt.y * r.px_per_pt));
  const int rad = static_cast<int>(std::ceil(radius_pt * r.px_per_pt));
  for (int y = cy - rad; y <= cy + rad; ++y)
    for (int x = cx - rad; x <= cx + rad; ++x)
      if (x >= 0 && y >= 0 && x < r.width && y < r.height && (x - cx) * (x - cx) + (y - cy) * (y - cy) <= rad * rad &&
          close_to(r.at(x, y), c, tol))
        return true;
  return false;
}

inline double perimeter(const Polyline& loop) {
  double len = 0.0;
  for (size_t i = 0; i < loop.size(); ++i) len += geometry::distance(loop[i], loop[(i + 1) % loop.size()]);
  return len;
}

// Arc length a section spans on its loop.
inline double span_of(const exporters::ReportSection& s, const Polyline& loop) {
  const double per = perimeter(loop);
  double span = std::fmod(s.s1 - s.s0, per);
  if (span < 0.0) span += per;
  if (span <= 1e-9 * per) span = s.length > 0.5 * per ? per : 0.0;
  return span;
}

// A 100 x 100 mm square (times `size` / 100) whose four sides are one section of each type,
// cut in order with a forward run per side, a reverse run back along the top, a link round
// the left side, and a square hole that cannot be reached, with a pilot hole and relief cut.
inline ReportInput synthetic_input(double size = 100.0) {
  const double k = size / 100.0;
  auto P = [k](double x, double y) { return Point{k * x, k * y}; };
  ReportInput in;
  auto& s = in.summary;
  s.source_file = "samples/synthetic_square.svg";
  s.units = "mm (test)";
  s.tool = "test-tool";
  s.kerf_version = "0.1.0";
  s.rmin = 127.0;
  s.feed = 26.6;
  s.cutting = 400.0 * k;
  s.reversing = 100.0 * k;
  s.link = 250.0 * k;
  s.duration = 28.2;
  s.complete = false;
  s.warnings = {"a warning the reviewer must see"};
  in.loops.push_back({{P(0, 0), P(100, 0), P(100, 100), P(0, 100)}, 0, false});
  in.loops.push_back({{P(40, 40), P(40, 60), P(60, 60), P(60, 40)}, 0, true});  // clockwise
  in.parts.push_back({0, {1}});
  in.closure.push_back({P(0, 0), P(100, 0), P(100, 100), P(0, 100)});
  const char types[4] = {'O', 'C', 'I', 'S'};
  for (int i = 0; i < 4; ++i)
    in.sections.push_back({i, 0, types[i], 100.0 * k * i, i == 3 ? 0.0 : 100.0 * k * (i + 1), 100.0 * k, i, 1, 5.0});
  const Polyline corners = in.loops[0].points;
  for (int i = 0; i < 4; ++i) {
    exporters::ReportRun r;
    r.kind = types[i];
    r.section = i;
    r.points = {corners[static_cast<size_t>(i)], corners[static_cast<size_t>((i + 1) % 4)]};
    in.runs.push_back(r);
    if (i == 2) {
      exporters::ReportRun back = r;
      back.direction = -1;
      back.points = {corners[3], corners[2]};
      in.runs.push_back(back);
      in.runs.push_back(r);
    }
  }
  exporters::ReportRun link;
  link.kind = 'L';
  link.points = {P(0, 0), P(-25, -20), P(-40, 50), P(-25, 120), P(0, 100)};
  in.runs.push_back(link);
  in.links.push_back({0, "dubins", 2, 3, 250.0 * k});
  exporters::ReportUnreachable u;
  u.loop = 1;
  u.length = 80.0 * k;
  u.points = {P(40, 40), P(40, 60), P(60, 60), P(60, 40), P(40, 40)};
  u.pilot_hole = P(50, 50);
  u.relief_cut = {P(50, 50), P(50, 40)};
  u.reason = "no 2*Rmin disc fits in this hole";
  in.unreachable.push_back(u);
  return in;
}

// A real plan of a sample, planned and timed by kerf plan's pipeline with the default tool.
struct RealPlan {
  planner::Plan plan;
  formats::Trajectory trajectory;
  exporters::PlanSource source;
  ReportInput input;
};

inline RealPlan plan_sample(const std::string& name) {
  const pipeline::Settings settings =
      pipeline::settings_for(formats::default_tool_profile(), formats::default_robot_profile());
  pipeline::Result run = pipeline::run("samples/" + name, settings, {});  // tests run in the source tree
  RealPlan r{std::move(run.plan), std::move(run.trajectory), run.source, {}};
  r.input = exporters::report_input(r.plan, r.trajectory, r.source);
  return r;
}

inline void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream f(path, std::ios::binary);
  f << bytes;
}

}  // namespace kerf::test
