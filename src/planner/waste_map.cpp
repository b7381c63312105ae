#include "planner/waste_map.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

#include "geometry/invariant.hpp"
#include "planner/depth_grid.hpp"
#include "planner/edge_index.hpp"
#include "planner/tuning.hpp"

namespace kerf::planner {

using geometry::Point;
using geometry::cgal::Segment;

struct WasteMap::Edges {
  Edges(std::vector<Segment> segs, std::vector<Edge> l) : index(std::move(segs)), links(std::move(l)) {}
  EdgeIndex index;
  std::vector<Edge> links;
};

namespace {

std::vector<Segment> segments_of(const geometry::Outline& target) {
  std::vector<Segment> segs;
  size_t total = 0;
  for (const geometry::Loop& loop : target.loops) total += loop.points.size();
  segs.reserve(total);
  for (const geometry::Loop& loop : target.loops)
    for (size_t i = 0, n = loop.points.size(); i < n; ++i) segs.push_back({loop.points[i], loop.points[(i + 1) % n]});
  return segs;
}

}  // namespace

std::shared_ptr<const WasteMap::Edges> WasteMap::edges_of(const geometry::Outline& target) {
  std::vector<Edge> links;  // in the order segments_of lists the edges
  for (const geometry::Loop& loop : target.loops) {
    const size_t n = loop.points.size(), first = links.size();
    for (size_t i = 0; i < n; ++i) links.push_back({first + (i + n - 1) % n, first + (i + 1) % n});
  }
  return std::make_shared<const Edges>(segments_of(target), std::move(links));  // built in place
}

WasteMap::WasteMap(const geometry::Outline& target, double tol) : WasteMap(edges_of(target), tol) {}

WasteMap::WasteMap(std::shared_ptr<const Edges> edges, double tol)
    : edges_(std::move(edges)), grid_(std::make_unique<DepthGrid>()), memo_(std::make_unique<DepthMemo>()), tol_(tol) {}

WasteMap WasteMap::fork() const { return WasteMap(edges_, tol_); }

WasteMap::~WasteMap() = default;
WasteMap::WasteMap(WasteMap&&) noexcept = default;

double WasteMap::clearance(Point q) const {
  if (edges_->index.empty()) return INFINITY;
  return edges_->index.nearest(q).distance;
}

double WasteMap::depth(Point q) const {
  if (edges_->index.empty()) return -INFINITY;
  return memo_->get(q, [this](Point p) { return exact_depth(p); });
}

double WasteMap::exact_depth(Point q) const {
  const auto hit = edges_->index.nearest(q);
  if (hit.distance == 0.0) return 0.0;
  const auto& segs = edges_->index.segments();
  const Segment& s = segs[hit.index];
  // Material lies left of every edge (outer loops CCW, holes CW). Near a vertex the side
  // is decided by both edges meeting there: convex corners need both, reflex either.
  auto left_of = [&](const Segment& e) { return geometry::cross(e.b - e.a, q - e.a) > 0; };
  const double eps = 1e-12 * (1.0 + geometry::norm(s.b - s.a));
  bool inside;
  // Each distance once (they were taken again to tell the ends apart): the same doubles.
  const double to_a = geometry::distance(hit.point, s.a), to_b = geometry::distance(hit.point, s.b);
  if (to_a <= eps || to_b <= eps) {
    const bool at_start = to_a <= to_b;
    const Segment& in = at_start ? segs[edges_->links[hit.index].prev] : s;
    const Segment& out = at_start ? s : segs[edges_->links[hit.index].next];
    const bool convex = geometry::cross(in.b - in.a, out.b - out.a) > 0;
    inside = convex ? (left_of(in) && left_of(out)) : (left_of(in) || left_of(out));
  } else {
    inside = left_of(s);
  }
  return inside ? hit.distance : -hit.distance;
}

// A grid bound decides a probe only this far (mm) from the threshold: far beyond the
// rounding of the depths and distances it adds.
constexpr double kBoundMargin = 1e-6;

WasteMap::DepthBounds WasteMap::depth_bounds(Point q, double level) const {
  if (edges_->index.empty()) return {-INFINITY, -INFINITY};
  if (const double* d = memo_->find(q)) return {*d, *d};  // known: no cell to fill
  const DepthGrid::Bound b =
      grid_->bound(q, level - kBoundMargin, level + kBoundMargin, [this](Point c) { return depth(c); });
  if (b.lo > level + kBoundMargin || b.hi < level - kBoundMargin) return {b.lo, b.hi};
  const double d = depth(q);
  return {d, d};
}

double WasteMap::depth_at_most(Point q, double below) const {
  if (edges_->index.empty()) return -INFINITY;
  if (const double* d = memo_->find(q)) return *d;
  const DepthGrid::Bound b =
      grid_->bound(q, below - kBoundMargin, INFINITY, [this](Point c) { return depth(c); });
  if (b.hi < below - kBoundMargin) return b.hi + kBoundMargin;
  return depth(q);
}

bool WasteMap::segment_in_waste(Point a, Point b, bool an_end_in_waste) const {
  return test_segment(a, b, an_end_in_waste).in_waste;
}

WasteMap::SegmentTest WasteMap::test_segment(Point a, Point b, bool an_end_in_waste) const {
  if (edges_->index.empty()) return {true, true};
  // Split [a, b] where it meets the boundary; each piece lies on one side, so its midpoint
  // decides. Contacts closer than tol to an end do not split (paths start and end on L).
  const Point d = b - a;
  const double len2 = geometry::dot(d, d);
  // Both lists in buffers kept between calls: no allocation per chord.
  std::vector<size_t>& met = met_;
  edges_->index.intersected(a, b, met);
  // No edge met (touching counts): one piece, on the side of its ends.
  if (met.empty() && an_end_in_waste) return {true, true};
  std::vector<double>& cuts = cuts_;
  cuts.assign({0.0, 1.0});
  if (len2 > 0) {
    for (size_t k : met) {
      const Segment& e = edges_->index.segments()[k];
      const Point f = e.b - e.a;
      const double den = geometry::cross(d, f);
      if (std::abs(den) > 1e-12 * std::sqrt(len2 * geometry::dot(f, f))) {
        const double t = geometry::cross(e.a - a, f) / den;
        cuts.push_back(std::clamp(t, 0.0, 1.0));
      } else {
        // Collinear overlap: project the edge's ends.
        cuts.push_back(std::clamp(geometry::dot(e.a - a, d) / len2, 0.0, 1.0));
        cuts.push_back(std::clamp(geometry::dot(e.b - a, d) / len2, 0.0, 1.0));
      }
    }
  }
  std::sort(cuts.begin(), cuts.end());
  for (size_t i = 0; i + 1 < cuts.size(); ++i) {
    if (cuts[i + 1] - cuts[i] <= 0) continue;
    const Point m = a + (0.5 * (cuts[i] + cuts[i + 1])) * d;
    if (beyond_tol(m)) return {false, met.empty()};
  }
  return {!beyond_tol(a) && !beyond_tol(b), met.empty()};
}

// A point in waste at clearance c has no boundary within c: every chord with both ends
// inside that disc lies in waste (the disc is convex), so one nearest-edge query passes a
// whole run of chords, and the exact segment test is left for chords near the boundary.
// The same answer as testing every chord; far fewer queries on paths through open waste
// (docs/performance.md). kClearanceShrink keeps the disc inside the query's rounding.
constexpr double kClearanceShrink = 1.0 - 1e-9;
// A pose skipped by its arc length (a chord is never longer than its arc) keeps this far,
// relative to its coordinates and the disc, inside the disc: far beyond the rounding of the
// poses and arc lengths, so the exact distance test would hold it too.
constexpr double kSkipMargin = 1e-9;

namespace {

// A disc's radius less the skip margin: a point within this of the centre, by arc length,
// surely lies in the disc (kSkipMargin, relative to the centre's coordinates and the radius).
double sure_radius(Point c, double r) { return r - kSkipMargin * (1.0 + std::abs(c.x) + std::abs(c.y) + r); }

// |a - b| without hypot's care for overflow (coordinates are mm): within an ulp or two of
// geometry::distance, far inside the discs' kClearanceShrink, so every disc stays waste.
double plain_distance(Point a, Point b) {
  const double dx = a.x - b.x, dy = a.y - b.y;
  return std::sqrt(dx * dx + dy * dy);
}

// polyline_in_waste fed one point at a time, so a path sampled as it goes is never sampled
// past the chord that leaves the waste. The answer is whether every chord passes
// segment_in_waste: a chord inside the clearance disc of a point in waste passes it without
// being tested (it meets no edge, and its points are in waste), so which discs are asked for
// changes the work, not the answer. A disc is asked for at a chord's start when the last
// one held a chord; near the boundary, where discs hold none, a chord that met no edge from
// an end in waste ends in waste too, and the next chord is tested from there, with no
// nearest-edge query, up to kChordsWithoutDisc chords before a disc is asked for again.
class ChordRun {
 public:
  explicit ChordRun(const WasteMap& waste) : waste_(waste) {}
  // False when the chord from the point before into p leaves the waste.
  bool add(Point p) {
    if (!started_) {
      started_ = true;
      start_at(p, false);
      return true;
    }
    for (;;) {
      if (!radius_known_ && want_disc()) {
        // A grid cell's bound, when it holds a few chords, is disc enough: no nearest-edge
        // query for the points that paths through open waste pass one after another.
        const double d = waste_.depth_at_most(from_, -tuning::kDiscChords * plain_distance(from_, p));
        radius_ = -d * kClearanceShrink;
        from_in_waste_ = d < 0;
        radius_known_ = true;
      }
      if (radius_known_ && radius_ > 0) {
        const double r = plain_distance(from_, p);
        if (r < radius_) {
          last_ = p;
          absorbed_ = true;
          reach_ = r;
          return true;
        }
      }
      if (!absorbed_) break;
      start_at(last_, true);  // the chords up to last_ lie in the disc: go on from there
      useful_disc_ = true;
    }
    const WasteMap::SegmentTest t = waste_.test_segment(from_, p, from_in_waste_);
    if (!t.in_waste) return false;
    if (radius_known_) useful_disc_ = false;  // it did not hold this chord
    start_at(p, from_in_waste_ && t.met_no_edge);
    return true;
  }
  // How much farther than the last point added a point may lie (along any path from it)
  // and surely be in the disc that holds that point, so that add() would only absorb it;
  // not above zero when no disc holds the last point.
  double slack() const {
    if (!(radius_known_ && absorbed_ && radius_ > 0)) return 0.0;
    return sure_radius(from_, radius_) - reach_;
  }
  // add(p) for a point within slack() of the last one along the path: absorbed.
  void absorb(Point p) {
    reach_ = plain_distance(from_, p);
    KERF_ASSERT(reach_ < radius_, "a point skipped by its arc length lies in the disc");
    last_ = p;
  }

 private:
  bool want_disc() {
    if (useful_disc_ || !from_in_waste_ || ++without_disc_ > tuning::kChordsWithoutDisc) {
      without_disc_ = 0;
      return true;
    }
    return false;
  }
  void start_at(Point p, bool in_waste) {
    from_ = p;
    from_in_waste_ = in_waste;
    radius_known_ = absorbed_ = false;
  }
  const WasteMap& waste_;
  bool started_ = false, radius_known_ = false, absorbed_ = false;
  bool from_in_waste_ = false;  // the depth at from_ is known to be below zero
  bool useful_disc_ = true;     // the last disc asked for held a chord
  int without_disc_ = 0;        // chords tested since the last disc
  Point from_{}, last_{};
  double radius_ = 0.0;
  double reach_ = 0.0;  // |last_ - from_| when absorbed_
};

// Indices 0..n-1 middle first, then the middles of each half, and so on.
std::vector<size_t> middle_out(size_t n) {
  std::vector<size_t> order;
  order.reserve(n);
  std::vector<std::pair<size_t, size_t>> spans{{0, n}};  // half-open
  for (size_t k = 0; k < spans.size(); ++k) {
    const auto [lo, hi] = spans[k];
    if (lo >= hi) continue;
    const size_t mid = lo + (hi - lo) / 2;
    order.push_back(mid);
    spans.push_back({lo, mid});
    spans.push_back({mid + 1, hi});
  }
  return order;
}

// The first k in [i, end) for which within(k) is false (end if none), for a `within` that
// holds up to some k and not after: arc lengths never decrease along a path's samples (each
// segment's start is the sum of the lengths before it, the very double its last sample has),
// so arc(k) - base < slack is such a test. Steps of 1, 2, 4, ... then halving: a disc that
// holds a few hundred samples costs a few dozen arc lengths, not all of them.
template <class Within>
size_t first_beyond(size_t i, size_t end, Within within) {
  size_t lo = i, hi = end;  // within(k) for every k < lo; not within(hi) unless hi == end
  for (size_t step = 1; lo < end; step *= 2) {
    const size_t k = std::min(lo + step - 1, end - 1);
    if (!within(k)) {
      hi = k;
      break;
    }
    lo = k + 1;
  }
  while (lo < hi) {
    const size_t mid = lo + (hi - lo) / 2;
    if (within(mid))
      lo = mid + 1;
    else
      hi = mid;
  }
  return lo;
}

// The fine test of path_in_waste over poses first..end-1 (the chords between them): add()
// for every pose, but the poses that the disc holding the last one surely holds by their
// arc length (a chord is never longer than its arc) are skipped without being made, and the
// last of them is absorbed: the same chords tested.
bool chords_in_waste(const PathSamples& ps, ChordRun& run, size_t first, size_t end) {
  for (size_t i = first; i < end;) {
    if (const double slack = run.slack(); i > first && slack > 0) {
      const double base = ps.arc(i - 1);
      const size_t j = first_beyond(i, end, [&](size_t k) { return ps.arc(k) - base < slack; });
      if (j > i) {
        run.absorb(ps.pose(j - 1).p);
        i = j;
        continue;
      }
    }
    if (!run.add(ps.pose(i).p)) return false;
    ++i;
  }
  return true;
}

// Probes for probes_in_waste: the given poses, or a path's samples made as they are asked
// for, with their arc lengths (then a probe a disc surely holds is never made).
struct PoseProbes {
  static constexpr bool kHasArc = false;
  const std::vector<geometry::Pose>& poses;
  size_t size() const { return poses.size(); }
  Point point(size_t k) const { return poses[k].p; }
  double arc(size_t) const { return 0.0; }
};
struct PathProbes {
  static constexpr bool kHasArc = true;
  const PathSamples& samples;
  size_t size() const { return samples.size(); }
  Point point(size_t k) const { return samples.pose(k).p; }
  double arc(size_t k) const { return samples.arc(k); }
};

}  // namespace

bool WasteMap::polyline_in_waste(const std::vector<Point>& pts) const {
  ChordRun run(*this);
  for (Point p : pts)
    if (!run.add(p)) return false;
  return true;
}

bool WasteMap::points_in_waste(const std::vector<geometry::Pose>& probes) const {
  return probes_in_waste(PoseProbes{probes});
}

// Whether every point is at most tol into material: the answer does not depend on the
// order, so the middle goes first (a candidate that enters material mostly does so away
// from its ends, where it leaves and joins the curve), and a point inside the clearance
// disc of a point already found in waste is in waste without a query.
// A probe whose arc length lies within a disc's radius of the disc's centre's (both on one
// path) lies in the disc, and is skipped as the exact test would skip it.
constexpr size_t kCachedOrders = 256;

template <class Probes>
bool WasteMap::probes_in_waste(const Probes& probes) const {
  std::vector<Disc>& discs = discs_;  // kept between calls: no allocation per path
  discs.clear();
  auto add_disc = [&](Point c, double r, double s) {
    discs.push_back({c, r, s, sure_radius(c, r)});
  };
  // A path's probes number a few dozen: their orders are made once.
  const size_t n = probes.size();
  std::vector<size_t> own;
  if (n < kCachedOrders && middle_out_.size() <= n) middle_out_.resize(n + 1);
  std::vector<size_t>& order = n < kCachedOrders ? middle_out_[n] : own;
  if (order.size() != n) order = middle_out(n);
  for (size_t k : order) {
    double s = 0.0;
    if constexpr (Probes::kHasArc) {
      s = probes.arc(k);
      if (std::any_of(discs.begin(), discs.end(), [&](const Disc& d) { return std::abs(s - d.s) < d.sure; }))
        continue;
    }
    const Point q = probes.point(k);
    if (std::any_of(discs.begin(), discs.end(), [&](const Disc& d) { return plain_distance(d.c, q) < d.r; }))
      continue;
    if (const double* known = memo_->find(q)) {  // probed before (a path's ends): no cell to fill
      if (*known > tol_) return false;
      if (*known < 0) add_disc(q, -*known * kClearanceShrink, s);
      continue;
    }
    // Depth is 1-Lipschitz: a cell of the grid often decides the probe without a query.
    const DepthGrid::Bound b =
        grid_->bound(q, tol_ - kBoundMargin, tol_ + kBoundMargin, [this](Point c) { return depth(c); });
    if (b.lo > tol_ + kBoundMargin) return false;
    if (b.hi < tol_ - kBoundMargin) {
      if (b.hi < 0) add_disc(q, -b.hi * kClearanceShrink, s);
      continue;
    }
    const double d = depth(q);
    if (d > tol_) return false;
    if (d < 0) add_disc(q, -d * kClearanceShrink, s);
  }
  return true;
}

bool WasteMap::path_in_waste(const DubinsPath& path) const {
  // Most candidates that fail go deep into material: a few dozen point probes reject them
  // before the fine test, whose chords stay within tol/2 of the arcs. Both make only the
  // poses their discs do not surely hold.
  const double coarse_step = std::max(path.length / 32.0, 1.0);
  if (!probes_in_waste(PathProbes{PathSamples(path, coarse_step, INFINITY)})) return false;
  // The fine test is every chord's: its last kTailFirstMm go first, as a run of their own,
  // then the rest from the start. A link that fails the fine test mostly grazes the curve
  // just before the pose it arrives at (a touch behind a crest).
  const PathSamples ps(path, 50.0, 0.5 * tol_);
  size_t tail = ps.size() - 1;
  while (tail > 0 && ps.arc(tail - 1) > path.length - tuning::kTailFirstMm) --tail;
  ChordRun last(*this);
  if (tail > 0 && !chords_in_waste(ps, last, tail - 1, ps.size())) return false;
  ChordRun run(*this);
  return chords_in_waste(ps, run, 0, tail > 0 ? tail : ps.size());
}

}  // namespace kerf::planner
