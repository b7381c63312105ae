// ARC, CIRCLE and ELLIPSE: flattened in the entity's own frame to the chord tolerance divided
// by the frame's stretch into mm.
#include <algorithm>
#include <cmath>

#include "formats/dxf/builder.hpp"
#include "formats/dxf/values.hpp"
#include "geometry/flatten.hpp"

namespace kerf::formats::dxf {

void Builder::arc(size_t id, const std::string& layer, const Context& ctx, const ArcE& a) {
  const auto m = frame(id, ctx, a.ext);
  if (!m) return;
  if (!(a.r > 0)) fail(id, layer, ctx, "radius " + num(a.r) + " is not positive");
  check_size(id, layer, ctx, *m, a.r, "radius");
  double sweep = a.a1 - a.a0;
  if (!a.circle) {
    sweep = std::fmod(sweep, 360.0);
    if (sweep <= 1e-12) sweep += 360.0;  // equal angles: AutoCAD draws a full circle
  }
  const bool full = std::abs(sweep - 360.0) < 1e-9;
  Polyline pts = g::flatten_arc(a.c, a.r, a.a0 * kPi / 180, sweep * kPi / 180, local_tol(*m), points_);
  if (full) pts.back() = pts.front();
  emit(id, layer, ctx, *m, std::move(pts), full);
}

void Builder::ellipse(size_t id, const std::string& layer, const Context& ctx, const EllipseE& e) {
  auto m = frame(id, ctx, e.ext);
  if (!m) return;
  const double major = g::norm(e.major);
  if (!(major > 0)) fail(id, layer, ctx, "major axis has zero length");
  if (!(e.ratio > 0 && e.ratio <= 1 + 1e-9))
    fail(id, layer, ctx, "axis ratio " + num(e.ratio) + " is not in (0, 1]");
  check_size(id, layer, ctx, *m, major, "major axis");
  // Centre and axis are in world coordinates; a -Z extrusion only turns the
  // parameter direction, which is a mirror about the major axis.
  m = ctx.m;
  if (e.ext[2] < 0) {
    const Point u = (1.0 / major) * e.major;
    const Affine refl{2 * u.x * u.x - 1, 2 * u.x * u.y, 2 * u.x * u.y, 2 * u.y * u.y - 1, 0, 0};
    m = ctx.m.after(Affine::translate(e.c)).after(refl).after(Affine::translate(-1.0 * e.c));
  }
  double t0 = e.t0, t1 = e.t1;
  // A parameter far outside a turn is a corrupt file's (fuzz_dxf found 4.4e97): adding 2 pi to
  // it changes nothing, and the loops below never ended. Beyond two turns either way, both are
  // taken to one turn by fmod, which is exact, so the loops run at most twice; within two
  // turns nothing changes (a file's 6.28318530718 for 2 pi must stay a full ellipse).
  constexpr double kParameterKept = 4 * kPi;
  if (std::abs(t0) > kParameterKept || std::abs(t1) > kParameterKept) {
    t0 = std::fmod(t0, 2 * kPi);
    t1 = std::fmod(t1, 2 * kPi);
  }
  while (t1 <= t0) t1 += 2 * kPi;
  while (t1 - t0 > 2 * kPi + 1e-12) t1 -= 2 * kPi;
  const bool full = std::abs(t1 - t0 - 2 * kPi) < 1e-9;
  // flatten_ellipse sizes its uniform parameter step for the radius b^2/a, but the
  // sagitta of a step dt is at most a dt^2 / 8 (at the ends of the major axis, where
  // the speed is b): asking for tol * (b/a)^2 gives the step that keeps it within tol.
  const double ratio = std::min(e.ratio, 1.0);
  Polyline pts = g::flatten_ellipse(e.c, e.major, ratio, t0, t1, local_tol(*m) * ratio * ratio, points_);
  if (full) pts.back() = pts.front();
  emit(id, layer, ctx, *m, std::move(pts), full);
}

}  // namespace kerf::formats::dxf
