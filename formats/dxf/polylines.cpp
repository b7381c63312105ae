// LWPOLYLINE and POLYLINE (2D, and 3D with z dropped): straight and bulged segments, open or
// closed. POLYLINE meshes and polyface meshes are skipped as not cuttable.
#include <cmath>
#include <variant>

#include "formats/dxf/builder.hpp"
#include "geometry/flatten.hpp"

namespace kerf::formats::dxf {
namespace {

// A bulge (tan of a quarter of the arc's angle) this small is a straight segment: the arc's
// sagitta on a 1 km chord would be 0.25 nm (the straight segments of the bulged polylines in
// tests/formats/dxf_reader_test.cpp, DxfOrder.PolylineDirectionAndOldStylePolyline).
constexpr double kStraightBulge = 1e-12;

bool is_arc(double bulge) { return std::abs(bulge) >= kStraightBulge; }

// The radius of the arc with chord c and this bulge.
double bulge_radius(double c, double bulge) {
  return c * (1 + bulge * bulge) / (4 * std::abs(bulge));
}

void append_bulge(Polyline& out, Point a, Point b, double bulge, double tol, g::PointBudget& budget) {
  const double c = g::distance(a, b);
  if (c == 0) return;
  if (std::abs(bulge) < kStraightBulge) {
    budget.take(1);
    out.push_back(b);
    return;
  }
  const double theta = 4 * std::atan(bulge);
  const double r = bulge_radius(c, bulge);
  const Point left{-(b.y - a.y) / c, (b.x - a.x) / c};
  const Point centre = 0.5 * (a + b) + (c * (1 - bulge * bulge) / (4 * bulge)) * left;
  Polyline arc = g::flatten_arc(centre, r, std::atan2(a.y - centre.y, a.x - centre.x), theta, tol, budget);
  arc.back() = b;
  out.insert(out.end(), arc.begin() + 1, arc.end());
}

Polyline flatten_bulges(const std::vector<Vtx>& v, bool closed, double tol, g::PointBudget& budget) {
  budget.take(closed ? 2 : 1);  // the first point, and its repeat at the end of a closed one
  Polyline pts{v[0].p};
  const size_t segs = closed ? v.size() : v.size() - 1;
  for (size_t i = 0; i < segs; ++i)
    append_bulge(pts, v[i].p, v[(i + 1) % v.size()].p, v[i].bulge, tol, budget);
  if (closed) pts.push_back(pts.front());
  return pts;
}

}  // namespace

void Builder::polyline(size_t id, const std::string& layer, const Context& ctx, const PolyE& p) {
  const Record& r = rec(id);
  std::vector<Vtx> v = p.v;
  bool world = false;
  if (r.type == "POLYLINE") {
    if (p.flags & (16 | 64)) {
      note(unsupported_, "POLYLINE mesh", id);
      return;
    }
    world = (p.flags & 8) != 0;  // 3D polyline: world coordinates, z dropped
    if (world) note(flattened3d_, "3D POLYLINE", id);
    append_vertex_records(id, v);
  }
  const auto m = world ? std::optional<Affine>(ctx.m) : frame(id, ctx, p.ext);
  if (!m) return;
  bool closed = (p.flags & 1) != 0;
  if (closed && v.size() > 1 && v.front().p == v.back().p) v.pop_back();
  if (v.size() < 2) {
    note(degenerate_, r.type, id);
    return;
  }
  check_bulges(id, layer, ctx, *m, v, closed);
  emit(id, layer, ctx, *m, flatten_bulges(v, closed, local_tol(*m), points_), closed);
}

// A POLYLINE's vertices follow it as VERTEX records; spline frame points (flag 16) are not drawn.
void Builder::append_vertex_records(size_t id, std::vector<Vtx>& v) const {
  for (size_t j = id + 1; j < scan_.records.size() && rec(j).type == "VERTEX"; ++j) {
    if (rec(j).flags & 16) continue;
    if (const auto* vx = std::get_if<VertexE>(&data_[j])) v.push_back(vx->v);
  }
}

void Builder::check_bulges(size_t id, const std::string& layer, const Context& ctx, const Affine& m,
                           const std::vector<Vtx>& v, bool closed) const {
  for (size_t i = 0; i + 1 < v.size() || (closed && i < v.size()); ++i) {
    const Vtx& a = v[i];
    const Vtx& b = v[(i + 1) % v.size()];
    if (is_arc(a.bulge))
      check_size(id, layer, ctx, m, bulge_radius(g::distance(a.p, b.p), a.bulge), "arc radius");
  }
}

}  // namespace kerf::formats::dxf
