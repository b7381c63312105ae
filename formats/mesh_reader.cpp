// Meshes through assimp: the outline is the cross-section with a plane z = Z (default) or the
// silhouette, the boundary of the mesh's projection onto XY.
//
// Section: every triangle that crosses the plane gives one segment between two points on its
// crossing edges. A vertex exactly on the plane counts as above it (symbolic perturbation:
// the plane sits an infinitesimal below Z), so triangles and edges lying in the plane give
// nothing and no segment is found twice; at Z = the mesh's lowest z it counts as below instead,
// so slicing at the bottom face still gives that face. Segments are joined through the mesh
// edge they end on (exact, topological), so big meshes need no geometric search; points on an
// edge between two coplanar triangles (a quad's diagonal) are dropped, as they lie on a
// straight run. Chains that do not close (a non-watertight mesh) are joined within the join
// tolerance; a chain whose ends are within kSectionGapClose of each other is closed with a
// straight edge (a warning names the gap), and the rest are refused with their ends, or
// skipped with --open-chains skip. A failed section names the mesh as not watertight when it
// is not, and suggests the silhouette.
//
// Silhouette: the union (CGAL, exact) of the triangles projected onto XY. For a closed,
// consistently oriented mesh only the triangles facing one way (counter-clockwise in
// projection) are needed: every vertical line through the solid leaves it through such a
// triangle, so they alone cover the projection, at half the work. Other meshes use every
// triangle with non-zero projected area.
//
// assimp runs in a child process (mesh_import.hpp), which applies node transforms in double
// and sends back a welded triangle soup. slice_z is in mm like every length inside
// kerf. Vertices come as 32-bit floats (assimp's ai_real): about 7 significant digits.
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <sstream>
#include <unordered_map>

#include "formats/mesh_import.hpp"
#include "formats/readers.hpp"
#include "formats/size_limit.hpp"
#include "geometry/cgal/polygon_union.hpp"
#include "geometry/point_budget.hpp"
#include "geometry/ring.hpp"

namespace kerf::formats {
namespace {

using geometry::Piece;
using geometry::Point;
using geometry::Polyline;
using mesh::Soup;
using mesh::Triangle;
using mesh::Vertex;

std::string mm(double v) { return mesh::format_number(v) + " mm"; }

std::string z_range(const Soup& soup) { return mm(soup.zmin) + " to " + mm(soup.zmax); }

std::string face_name(const Soup& soup, const Triangle& t) {
  return soup.mesh_names[t.mesh] + " face " + std::to_string(t.face);
}


Piece closed_piece(Polyline ring, std::string origin) {
  ring.push_back(ring.front());  // chain_pieces sees a piece whose ends meet as a loop
  return {std::move(ring), std::move(origin)};
}

// Loops too thin to cut (the plane only grazes the mesh) are dropped, as build_outline would
// reject them; same threshold.
bool encloses_area(const Polyline& ring, const geometry::Tolerances& tol) {
  if (ring.size() < 3) return false;
  const double merge_eps = 0.01 * std::min(tol.chord, tol.join);
  return std::abs(geometry::signed_area(ring)) > merge_eps * geometry::perimeter(ring);
}

// --- section ---------------------------------------------------------------------------

// An open section chain whose ends are this close (mm) is closed with a straight edge: a
// missing triangle or a crack in a scanned mesh, not a missing wall. Pinned by
// tests/formats/mesh_reader_test.cpp (SmallGapClosed, NonWatertightSection).
constexpr double kSectionGapClose = 1.0;

std::string gap_warning(const geometry::OpenChain& c) {
  return "closed a gap of " + mm(geometry::distance(c.front.at, c.back.at)) + " in the section between (" +
         mesh::format_number(c.front.at.x) + ", " + mesh::format_number(c.front.at.y) + ") and (" + mesh::format_number(c.back.at.x) + ", " +
         mesh::format_number(c.back.at.y) + ") mm";
}

// Chains the section's segments, closes small gaps, and refuses or skips the other open chains.
geometry::Outline finish_section(const std::string& path, std::vector<Piece> pieces,
                                 const ReadOptions& options, std::vector<std::string>& warnings) {
  geometry::Chains chains = geometry::chain_pieces_keep_open(std::move(pieces), options.tol.join);
  std::vector<geometry::OpenChain> open;
  for (geometry::OpenChain& c : chains.open) {
    const bool small = geometry::distance(c.front.at, c.back.at) <= kSectionGapClose && c.points.size() > 2;
    if (!small) {
      open.push_back(std::move(c));
      continue;
    }
    warnings.push_back(gap_warning(c));
    chains.loops.push_back({std::move(c.points), c.front.origin + " (gap closed)"});
  }
  if (!open.empty()) {
    if (options.open_chains == OpenChains::Error)
      throw InputError(path, "", geometry::open_chain_error(open).what());
    for (const geometry::OpenChain& c : open) warnings.push_back(skipped_chain_warning(c));
  }
  return finish_loops(path, std::move(chains.loops), options, warnings);
}

struct Section {
  std::vector<Piece> pieces;
  size_t empty_loops = 0;
};

constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();

// Every triangle the plane crosses gives one point of the section, counted against `budget` as it
// is found.
Section slice(const std::string& path, const Soup& soup, double z, const geometry::Tolerances& tol,
              geometry::PointBudget& budget) {
  // At the lowest z nothing lies below the plane; perturb upwards there instead.
  const bool on_plane_is_above = z > soup.zmin;
  auto above = [&](uint32_t v) {
    const double vz = soup.vertices[v].z;
    return vz > z || (vz == z && on_plane_is_above);
  };
  // The crossing point of an edge, always computed from (below, above), so both triangles
  // on the edge get the same bits.
  auto cross_at = [&](uint32_t below, uint32_t up) {
    const Vertex& a = soup.vertices[below];
    const Vertex& b = soup.vertices[up];
    if (a.z == z) return Point{a.x, a.y};
    if (b.z == z) return Point{b.x, b.y};
    const double t = (z - a.z) / (b.z - a.z);
    return Point{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
  };

  // Segment s has ends 2s and 2s+1, each on a mesh edge (key) of triangle tri[s].
  struct End {
    uint64_t edge;
    uint32_t id;
  };
  std::vector<End> ends;
  std::vector<Point> at;           // per end
  std::vector<uint32_t> opposite;  // per end: the triangle's vertex off that edge
  std::vector<uint32_t> tri;       // per segment
  for (uint32_t ti = 0; ti < soup.triangles.size(); ++ti) {
    const Triangle& t = soup.triangles[ti];
    const bool up[3] = {above(t.v[0]), above(t.v[1]), above(t.v[2])};
    if (up[0] == up[1] && up[1] == up[2]) continue;
    // The vertex alone on its side, and the other two.
    int lone = 0;
    if (up[1] != up[0] && up[1] != up[2]) lone = 1;
    if (up[2] != up[0] && up[2] != up[1]) lone = 2;
    const uint32_t a = t.v[lone], b = t.v[(lone + 1) % 3], c = t.v[(lone + 2) % 3];
    try {
      budget.take(1);
    } catch (const geometry::PointLimitError& e) {
      throw InputError(path, face_name(soup, t), "the section has more than " + std::to_string(e.limit()) +
                                                   " points (kerf's limit)");
    }
    tri.push_back(ti);
    for (uint32_t other : {b, c}) {
      const uint64_t key = (static_cast<uint64_t>(std::min(a, other)) << 32) | std::max(a, other);
      ends.push_back({key, static_cast<uint32_t>(at.size())});
      at.push_back(up[lone] ? cross_at(other, a) : cross_at(a, other));
      opposite.push_back(other == b ? c : b);
    }
  }

  // Ends on the same edge pair up; an edge with one end (a hole in the mesh) or more than
  // two (non-manifold) breaks the chain there.
  std::sort(ends.begin(), ends.end(), [](const End& x, const End& y) {
    return x.edge != y.edge ? x.edge < y.edge : x.id < y.id;
  });
  std::vector<uint32_t> partner(at.size(), kNone);
  std::vector<bool> straight(at.size(), false);  // the point lies on a straight run
  for (size_t i = 0; i < ends.size();) {
    size_t j = i;
    while (j < ends.size() && ends[j].edge == ends[i].edge) ++j;
    if (j - i == 2) {
      const uint32_t e0 = ends[i].id, e1 = ends[i + 1].id;
      partner[e0] = e1;
      partner[e1] = e0;
      const Vertex& p = soup.vertices[static_cast<uint32_t>(ends[i].edge >> 32)];
      const Vertex& q = soup.vertices[static_cast<uint32_t>(ends[i].edge & 0xFFFFFFFFu)];
      const Vertex& c = soup.vertices[opposite[e0]];
      const Vertex& d = soup.vertices[opposite[e1]];
      const double u[3] = {q.x - p.x, q.y - p.y, q.z - p.z};
      const double v[3] = {c.x - p.x, c.y - p.y, c.z - p.z};
      const double w[3] = {d.x - p.x, d.y - p.y, d.z - p.z};
      const double det = u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
                         u[2] * (v[0] * w[1] - v[1] * w[0]);
      auto len = [](const double* x) { return std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]); };
      // Coplanar up to rounding: the two triangles are one flat face.
      const bool flat = std::abs(det) <= 1e-9 * len(u) * len(v) * len(w);
      straight[e0] = straight[e1] = flat;
    }
    i = j;
  }

  Section out;
  const size_t segments = tri.size();
  std::vector<bool> visited(segments, false);
  auto walk = [&](uint32_t entry, bool open) {
    const uint32_t first_seg = entry / 2;
    Polyline pts;
    std::vector<bool> drop;
    uint32_t e = entry;
    uint32_t last_seg = first_seg;
    pts.push_back(at[e]);
    drop.push_back(!open && straight[e]);
    while (true) {
      visited[e / 2] = true;
      last_seg = e / 2;
      const uint32_t x = e ^ 1u;
      const uint32_t next = partner[x];
      if (next == kNone) {
        pts.push_back(at[x]);
        drop.push_back(false);
        break;
      }
      if (next / 2 == first_seg) break;  // closed: x's point is the first point
      pts.push_back(at[x]);
      drop.push_back(straight[x]);
      e = next;
    }
    // Drop points on straight runs and exact repeats (a vertex on the plane).
    Polyline kept;
    kept.reserve(pts.size());
    for (size_t i = 0; i < pts.size(); ++i) {
      if (drop[i]) continue;
      if (!kept.empty() && kept.back() == pts[i]) continue;
      kept.push_back(pts[i]);
    }
    if (!open) {
      while (kept.size() > 1 && kept.back() == kept.front()) kept.pop_back();
      if (kept.size() < 3) {  // cannot happen for a real section; keep every point then
        kept.clear();
        for (Point p : pts)
          if (kept.empty() || kept.back() != p) kept.push_back(p);
      }
    }
    const Triangle& t0 = soup.triangles[tri[first_seg]];
    if (open) {
      const Triangle& t1 = soup.triangles[tri[last_seg]];
      std::string origin = "section of " + face_name(soup, t0);
      if (last_seg != first_seg) origin += " to face " + std::to_string(t1.face);
      if (t1.mesh != t0.mesh) origin += " of " + soup.mesh_names[t1.mesh];
      out.pieces.push_back({std::move(kept), std::move(origin)});
    } else if (encloses_area(kept, tol)) {
      out.pieces.push_back(closed_piece(std::move(kept), "section of " + soup.mesh_names[t0.mesh]));
    } else {
      ++out.empty_loops;
    }
  };
  // Open chains first, from their free ends, then the closed ones.
  for (uint32_t e = 0; e < at.size(); ++e)
    if (partner[e] == kNone && !visited[e / 2]) walk(e, true);
  for (uint32_t s = 0; s < segments; ++s)
    if (!visited[s]) walk(2 * s, false);
  return out;
}

// --- silhouette ------------------------------------------------------------------------

// Every directed edge is matched by exactly one reverse edge and none repeats.
bool closed_and_oriented(const Soup& soup) {
  std::vector<uint64_t> edges;
  edges.reserve(3 * soup.triangles.size());
  for (const Triangle& t : soup.triangles)
    for (int k = 0; k < 3; ++k)
      edges.push_back((static_cast<uint64_t>(t.v[k]) << 32) | t.v[(k + 1) % 3]);
  std::sort(edges.begin(), edges.end());
  if (std::adjacent_find(edges.begin(), edges.end()) != edges.end()) return false;
  for (uint64_t e : edges) {
    const uint64_t reverse = (e << 32) | (e >> 32);
    if (!std::binary_search(edges.begin(), edges.end(), reverse)) return false;
  }
  return true;
}

}  // namespace

Drawing read_mesh(const std::string& path, const ReadOptions& options) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, "", "no such file");
  if (!fs::is_regular_file(path, ec)) throw InputError(path, "", "not a regular file");
  refuse_larger_than(path, kMaxMeshBytes, "meshes");

  Drawing d;
  d.path = path;
  d.format = "mesh";
  if (options.units) {
    const auto scale = mm_per_named_unit(*options.units);
    if (!scale) throw InputError(path, "", "unknown unit '" + *options.units + "' (use mm, cm, m, in or ft)");
    d.mm_per_unit = *scale;
    d.units = *options.units + " (--units)";
  } else {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    // 3MF does declare a unit, but assimp does not pass it on.
    d.units = ext == ".3mf" ? "mm (assumed; assimp does not report the 3MF unit)"
                            : "mm (assumed; meshes carry no units)";
  }

  const Soup soup = mesh::import_soup_isolated(path, d.mm_per_unit, options.mesh_limits);
  if (soup.skipped_primitives > 0)
    d.warnings.push_back("skipped " + std::to_string(soup.skipped_primitives) +
                         " point and line primitives");

  std::vector<Piece> pieces;
  geometry::PointBudget budget(options.max_points);  // the section's points, or the silhouette's corners
  std::string what;  // the outline mode, for messages
  if (options.mesh_outline == MeshOutline::Section) {
    const double z = options.slice_z.value_or(0.5 * (soup.zmin + soup.zmax));
    if (!std::isfinite(z)) throw InputError(path, "", "the slice height is not a finite number");
    if (z < soup.zmin || z > soup.zmax)
      throw InputError(path, "", "the plane z = " + mm(z) + " misses the mesh, whose z range is " +
                                     z_range(soup));
    if (soup.zmin == soup.zmax)
      throw InputError(path, "", "the mesh is flat (z = " + mm(soup.zmin) +
                                     " throughout), so it has no section: use the silhouette");
    what = "section at z = " + mm(z);
    d.warnings.push_back(what + (options.slice_z ? " (--slice-z" : " (the middle") +
                         "; the mesh's z range is " + z_range(soup) + ")");
    Section section = slice(path, soup, z, options.tol, budget);
    if (section.empty_loops > 0)
      d.warnings.push_back("dropped " + std::to_string(section.empty_loops) +
                           " section loop(s) without area where the plane only grazes the mesh");
    if (section.pieces.empty())
      throw InputError(path, "", "the plane z = " + mm(z) +
                                     " only touches the mesh, nothing to cut (z range " +
                                     z_range(soup) + ")");
    pieces = std::move(section.pieces);
  } else {
    const bool closed = closed_and_oriented(soup);
    std::vector<Polyline> triangles;
    triangles.reserve(soup.triangles.size());
    for (const Triangle& t : soup.triangles) {
      if (!budget.fits(3))
        throw InputError(path, face_name(soup, t), "the silhouette unites more than " +
                                                       std::to_string(budget.limit()) + " triangle corners (kerf's limit)");
      budget.take(3);
      Polyline p;
      for (uint32_t v : t.v) p.push_back({soup.vertices[v].x, soup.vertices[v].y});
      triangles.push_back(std::move(p));
    }
    std::vector<Polyline> rings;
    try {
      rings = geometry::cgal::union_boundaries(
          triangles, closed ? geometry::cgal::UnionInput::CounterClockwise
                            : geometry::cgal::UnionInput::All);
    } catch (const std::exception& e) {
      throw InputError(path, "", std::string("the silhouette failed: ") + e.what());
    }
    what = "silhouette";
    d.warnings.push_back(
        std::string("silhouette: union of the ") +
        (closed ? "triangles facing one way (the mesh is closed)"
                : "triangles with area in projection (the mesh is not closed)") +
        ", projected onto XY");
    if (rings.empty())
      throw InputError(path, "", "no triangle has area in projection onto XY (the mesh is edge-on)");
    for (size_t i = 0; i < rings.size(); ++i)
      pieces.push_back(closed_piece(std::move(rings[i]), "silhouette boundary " + std::to_string(i + 1)));
  }

  const bool section = options.mesh_outline == MeshOutline::Section;
  try {
    d.outline = section ? finish_section(path, std::move(pieces), options, d.warnings)
                        : finish_outline(path, std::move(pieces), options, d.warnings);
  } catch (const InputError& e) {
    std::string reason = what + ": " + e.reason();
    if (section)
      reason += std::string(closed_and_oriented(soup) ? "" : " (the mesh is not watertight: some edge is not shared by exactly two "
                                                               "consistently oriented triangles)") +
                "; --mesh-outline silhouette reads the mesh's outline from above instead";
    throw InputError(path, e.where(), reason);
  }
  return d;
}

}  // namespace kerf::formats
