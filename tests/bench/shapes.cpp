// The generators of shapes.hpp. Parametric kinds are sampled uniformly in their parameter;
// the text and the sheet start from coarse loops (Cairo's flattened glyphs, rectangles and
// polygons) and are densified by adding points along their edges, so corners stay corners.
#include "tests/bench/shapes.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <stdexcept>

namespace kerf::bench {
namespace {

using geometry::Point;
using geometry::Polyline;
using geometry::SourceLoop;

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// A 500 mm blob with three lobes and a gentle bay: mostly O, a little I at Rmin 127.
double blob_radius(double t) { return 500.0 * (1.0 + 0.12 * std::cos(3 * t) + 0.05 * std::sin(5 * t)); }

Polyline polar(std::size_t n, double (*radius)(double)) {
  Polyline ring;
  ring.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = kTwoPi * static_cast<double>(i) / static_cast<double>(n);
    const double r = radius(t);
    ring.push_back({r * std::cos(t), r * std::sin(t)});
  }
  return ring;
}

// Noise of +-0.5 mm (the issue's) along the blob, as a digitised outline has it: random
// offsets at kNoiseKnots points round the loop (about 3 mm apart), interpolated smoothly
// between, so that the features do not change with the number of vertices drawn.
constexpr double kNoiseMm = 0.5;
constexpr std::size_t kNoiseKnots = 1000;
constexpr unsigned kNoiseSeed = 7;

// The wavy outline: a circle 1.8 m round with kWavyWaves waves, each a smooth dip
// (one cosine period) over half of its ~10 mm, the circle between; the dips' depth goes
// smoothly from 2 mm to 12 mm and back once round the loop. At Rmin 20 the circle between
// dips is on the closure (O) and every dip is cut from inside it (I, S).
constexpr double kWavyCircleMm = 1800.0;
constexpr double kWavyWaves = 181.0;
constexpr double kWavyLowMm = 2.0, kWavyHighMm = 12.0;

double wavy_radius(double t) {
  const double depth = 0.5 * (kWavyLowMm + kWavyHighMm) - 0.5 * (kWavyHighMm - kWavyLowMm) * std::cos(t);
  const double u = kWavyWaves * t / kTwoPi;
  const double w = 2.0 * (u - std::floor(u));  // 0..1 across the dip, 1..2 on the circle
  const double dip = w < 1.0 ? 0.5 * depth * (1.0 - std::cos(kTwoPi * w)) : 0.0;
  return kWavyCircleMm / kTwoPi - dip;
}

Polyline noisy_blob(std::size_t n) {
  std::mt19937_64 rng(kNoiseSeed);
  std::uniform_real_distribution<double> u(-kNoiseMm, kNoiseMm);
  std::vector<double> knot(kNoiseKnots);
  for (double& k : knot) k = u(rng);
  Polyline ring;
  ring.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = kTwoPi * static_cast<double>(i) / static_cast<double>(n);
    const double f = t / kTwoPi * static_cast<double>(kNoiseKnots);
    const auto j = static_cast<std::size_t>(f) % kNoiseKnots;
    const double w = f - std::floor(f), smooth = w * w * (3.0 - 2.0 * w);  // C1 between knots
    const double r = blob_radius(t) + (1.0 - smooth) * knot[j] + smooth * knot[(j + 1) % kNoiseKnots];
    ring.push_back({r * std::cos(t), r * std::sin(t)});
  }
  return ring;
}

// A gear: 120 teeth 10 mm deep on a 400 mm radius (pitch 21 mm, gaps far tighter than Rmin).
constexpr int kGearTeeth = 120;
double gear_radius(double t) {
  const double f = t * kGearTeeth / kTwoPi;
  const double u = f - std::floor(f);  // 0..1 along one tooth: rise, top, fall, root
  const double h = u < 0.2 ? u / 0.2 : u < 0.5 ? 1.0 : u < 0.7 ? (0.7 - u) / 0.2 : 0.0;
  return 400.0 + 10.0 * h;
}

// Adds points along the edges of `rings` (all loops share the budget in proportion to their
// edge lengths) until there are `total` points in all; never removes one.
std::vector<Polyline> densify(std::vector<Polyline> rings, std::size_t total) {
  std::size_t have = 0;
  double perimeter = 0.0;
  for (const Polyline& r : rings) {
    have += r.size();
    for (std::size_t i = 0; i < r.size(); ++i) perimeter += geometry::distance(r[i], r[(i + 1) % r.size()]);
  }
  if (total <= have || perimeter <= 0.0) return rings;
  const double extra = static_cast<double>(total - have);
  double walked = 0.0;
  std::size_t added = 0;
  for (Polyline& r : rings) {
    Polyline out;
    for (std::size_t i = 0; i < r.size(); ++i) {
      const Point a = r[i], b = r[(i + 1) % r.size()];
      walked += geometry::distance(a, b);
      // Cumulative rounding: the counts add up to `extra` exactly.
      const auto upto = static_cast<std::size_t>(std::llround(extra * walked / perimeter));
      const std::size_t k = upto - added;
      added = upto;
      out.push_back(a);
      for (std::size_t j = 1; j <= k; ++j) {
        const double f = static_cast<double>(j) / static_cast<double>(k + 1);
        out.push_back({a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)});
      }
    }
    r = std::move(out);
  }
  return rings;
}

struct CairoFree {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
  void operator()(cairo_path_t* p) const { cairo_path_destroy(p); }
};

// Glyph outlines of a line of text 150 mm high, flattened by Cairo to `tolerance` mm, y up.
constexpr const char* kText = "Kerf 2026 cuts";
std::vector<Polyline> glyphs(double tolerance) {
  std::unique_ptr<cairo_surface_t, CairoFree> surface(
      cairo_recording_surface_create(CAIRO_CONTENT_ALPHA, nullptr));
  std::unique_ptr<cairo_t, CairoFree> cr(cairo_create(surface.get()));
  cairo_select_font_face(cr.get(), "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  cairo_set_font_size(cr.get(), 150.0);
  cairo_set_tolerance(cr.get(), tolerance);
  cairo_move_to(cr.get(), 0.0, 0.0);
  cairo_text_path(cr.get(), kText);
  std::unique_ptr<cairo_path_t, CairoFree> path(cairo_copy_path_flat(cr.get()));
  std::vector<Polyline> out;
  for (int i = 0; i < path->num_data; i += path->data[i].header.length) {
    const cairo_path_data_t& d = path->data[i];
    if (d.header.type == CAIRO_PATH_MOVE_TO) out.emplace_back();
    if ((d.header.type == CAIRO_PATH_MOVE_TO || d.header.type == CAIRO_PATH_LINE_TO) && !out.empty())
      out.back().push_back({path->data[i + 1].point.x, -path->data[i + 1].point.y});
  }
  for (Polyline& r : out)  // Cairo repeats the start before CLOSE_PATH
    if (r.size() > 1 && geometry::distance(r.front(), r.back()) < 1e-9) r.pop_back();
  std::erase_if(out, [](const Polyline& r) { return r.size() < 3; });
  return out;
}

std::size_t count(const std::vector<Polyline>& rings) {
  std::size_t n = 0;
  for (const Polyline& r : rings) n += r.size();
  return n;
}

// The finest flattening that stays within the budget, then densified to it.
std::vector<Polyline> text(std::size_t n) {
  std::vector<Polyline> best = glyphs(2.0);
  for (const double tol : {1.0, 0.3, 0.1, 0.03, 0.01}) {
    std::vector<Polyline> g = glyphs(tol);
    if (count(g) > n) break;
    best = std::move(g);
  }
  return densify(std::move(best), n);
}

// 200 parts, 80 x 50 mm on a 100 x 70 mm pitch, each with a square hole and a hexagon hole.
constexpr int kSheetColumns = 20, kSheetRows = 10;
std::vector<Polyline> sheet(std::size_t n) {
  std::vector<Polyline> rings;
  for (int row = 0; row < kSheetRows; ++row) {
    for (int col = 0; col < kSheetColumns; ++col) {
      const double x = 100.0 * col, y = 70.0 * row;
      rings.push_back({{x, y}, {x + 80, y}, {x + 80, y + 50}, {x, y + 50}});
      rings.push_back({{x + 10, y + 15}, {x + 30, y + 15}, {x + 30, y + 35}, {x + 10, y + 35}});
      Polyline hex;
      for (int k = 0; k < 6; ++k)
        hex.push_back({x + 58 + 12 * std::cos(kTwoPi * k / 6), y + 25 + 12 * std::sin(kTwoPi * k / 6)});
      rings.push_back(std::move(hex));
    }
  }
  return densify(std::move(rings), n);
}

std::vector<SourceLoop> named(std::vector<Polyline> rings, std::string_view kind) {
  std::vector<SourceLoop> out;
  out.reserve(rings.size());
  for (std::size_t i = 0; i < rings.size(); ++i)
    out.push_back({std::move(rings[i]), std::string(kind) + " loop " + std::to_string(i)});
  return out;
}

}  // namespace

std::string_view to_string(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::Smooth: return "smooth";
    case ShapeKind::Noisy: return "noisy";
    case ShapeKind::Gear: return "gear";
    case ShapeKind::Text: return "text";
    case ShapeKind::Sheet: return "sheet";
    case ShapeKind::Wavy: return "wavy";
  }
  return "?";
}

ShapeKind shape_kind(std::string_view name) {
  for (const ShapeKind k : kAllShapeKinds)
    if (to_string(k) == name) return k;
  if (name == to_string(ShapeKind::Wavy)) return ShapeKind::Wavy;
  throw std::invalid_argument("unknown shape kind \"" + std::string(name) +
                              "\" (smooth, noisy, gear, text, sheet, wavy)");
}

std::vector<SourceLoop> make_loops(ShapeKind kind, std::size_t vertices) {
  switch (kind) {
    case ShapeKind::Smooth: return named({polar(vertices, blob_radius)}, to_string(kind));
    case ShapeKind::Noisy: return named({noisy_blob(vertices)}, to_string(kind));
    case ShapeKind::Gear: return named({polar(vertices, gear_radius)}, to_string(kind));
    case ShapeKind::Text: return named(text(vertices), to_string(kind));
    case ShapeKind::Sheet: return named(sheet(vertices), to_string(kind));
    case ShapeKind::Wavy: return named({polar(vertices, wavy_radius)}, to_string(kind));
  }
  return {};
}

}  // namespace kerf::bench
