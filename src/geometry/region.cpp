#include "geometry/region.hpp"

#include <boost/pending/disjoint_sets.hpp>

#include <algorithm>
#include <map>
#include <sstream>
#include <utility>

#include "geometry/cgal/contacts.hpp"
#include "geometry/cgal/segment_tree.hpp"
#include "geometry/cgal/winding.hpp"
#include "geometry/ring.hpp"

namespace kerf::geometry {
namespace {

using cgal::WindingRule;

// Where the region touches itself at a point, each side's corner is cut this fraction of the
// join tolerance back along its edges: far below what a cut can show, far above rounding
// noise (tests/geometry/region_test.cpp, TouchingSquaresSeparate).
constexpr double kPinchPullback = 0.25;

std::string at_text(Point p) {
  std::ostringstream s;
  s.precision(6);
  s << "(" << p.x << ", " << p.y << ") mm";
  return s.str();
}

std::string loop_name(size_t i, const std::string& origin) {
  std::string s = "loop " + std::to_string(i + 1);
  if (!origin.empty()) s += " (" + origin + ")";
  return s;
}

Polyline counter_clockwise(Polyline ring) {
  if (signed_area(ring) < 0) std::reverse(ring.begin(), ring.end());
  return ring;
}

WindingRule rule_of(Fill f) {
  return f == Fill::EvenOdd ? WindingRule::EvenOdd : WindingRule::NonZero;
}

// Loops that cross or touch, grouped: component[i] is the representative of loop i.
std::vector<size_t> components(size_t n, const cgal::Contacts& c, const std::vector<bool>& take) {
  std::vector<size_t> rank(n, 0), parent(n);
  boost::disjoint_sets<size_t*, size_t*> sets(rank.data(), parent.data());
  for (size_t i = 0; i < n; ++i) sets.make_set(i);
  for (const auto& p : c.pairs)
    if (take[p.a] && take[p.b]) sets.union_set(p.a, p.b);
  std::vector<size_t> rep(n);
  for (size_t i = 0; i < n; ++i) rep[i] = sets.find_set(i);
  return rep;
}

// Cuts every corner that the region's loops visit more than once by a short chord between
// the points `pullback` along its two edges, so the touching sides part. The chord's ends lie
// on the loop's own edges: nothing new can cross, and the area lost is ~pullback^2 / 2.
void separate_pinches(std::vector<SourceLoop>& loops, double pullback) {
  auto xy_less = [](Point a, Point b) { return a.x < b.x || (a.x == b.x && a.y < b.y); };
  std::vector<Point> all, twice;  // every vertex, sorted; those visited more than once
  for (const SourceLoop& l : loops) all.insert(all.end(), l.points.begin(), l.points.end());
  std::sort(all.begin(), all.end(), xy_less);
  for (size_t i = 1; i < all.size(); ++i)
    if (!xy_less(all[i - 1], all[i]) && (twice.empty() || xy_less(twice.back(), all[i]))) twice.push_back(all[i]);
  if (twice.empty()) return;
  for (SourceLoop& l : loops) {
    const Polyline& r = l.points;
    const size_t n = r.size();
    Polyline out;
    out.reserve(n);
    for (size_t i = 0; i < n; ++i) {
      const Point v = r[i];
      if (!std::binary_search(twice.begin(), twice.end(), v, xy_less)) {
        out.push_back(v);
        continue;
      }
      for (const Point w : {r[(i + n - 1) % n], r[(i + 1) % n]}) {
        const double len = distance(v, w);
        if (!(len > 0)) continue;
        out.push_back(v + (std::min(pullback, 0.25 * len) / len) * (w - v));
      }
    }
    l.points = std::move(out);
  }
}

// The loops of the union of these (each filled as if counter-clockwise), named after them.
std::vector<SourceLoop> unite(const std::vector<const SourceLoop*>& parts) {
  std::vector<Polyline> rings;
  for (const SourceLoop* p : parts) rings.push_back(counter_clockwise(p->points));
  std::vector<SourceLoop> out;
  for (cgal::WindingLoop& w : cgal::winding_boundary(rings, WindingRule::Positive)) {
    std::string origin = w.source >= 0 ? parts[static_cast<size_t>(w.source)]->origin
                                       : "union of " + parts.front()->origin + " and " +
                                             std::to_string(parts.size() - 1) + " more";
    out.push_back({std::move(w.points), std::move(origin)});
  }
  return out;
}

// The region of every filled element (by its own rule) and of the line art, united. With
// `known` None, no loops meet: nor do the loops of each element's region, which are some of
// them, whole.
std::vector<SourceLoop> filled_region(std::vector<SourceLoop> loops, cgal::RingContacts known) {
  std::map<int, std::vector<size_t>> groups;  // element -> its loops; line art under -1
  for (size_t i = 0; i < loops.size(); ++i)
    groups[loops[i].fill == Fill::Outline ? -1 : loops[i].group].push_back(i);
  std::vector<Polyline> rings;
  std::vector<std::string> names;
  for (const auto& [group, members] : groups) {
    std::vector<Polyline> own;
    for (size_t i : members) own.push_back(std::move(loops[i].points));
    const Fill fill = loops[members.front()].fill;
    const WindingRule rule = fill == Fill::Outline ? WindingRule::EvenOdd : rule_of(fill);
    for (cgal::WindingLoop& w : cgal::winding_boundary(own, rule, known)) {
      names.push_back(loops[members[w.source >= 0 ? static_cast<size_t>(w.source) : 0]].origin);
      rings.push_back(std::move(w.points));
    }
  }
  std::vector<SourceLoop> out;
  // One element's boundary by nesting is already the union's: its loops meet nowhere, run with
  // the region on their left from their first edge, in that edge's order, which is what the
  // nesting would give again.
  if (groups.size() == 1 && known == cgal::RingContacts::None) {
    for (size_t i = 0; i < rings.size(); ++i) out.push_back({std::move(rings[i]), std::move(names[i])});
    return out;
  }
  for (cgal::WindingLoop& w : cgal::winding_boundary(rings, WindingRule::Positive, known)) {
    std::string origin = w.source >= 0 ? names[static_cast<size_t>(w.source)] : "filled region";
    out.push_back({std::move(w.points), std::move(origin)});
  }
  return out;
}

// Replaces every group of line-art loops that cross or touch (or one loop that crosses
// itself) by the loops of their union. Returns how many loops were merged.
size_t unite_crossing_line_art(std::vector<SourceLoop>& loops, const cgal::Contacts& c) {
  std::vector<bool> line_art(loops.size());
  for (size_t i = 0; i < loops.size(); ++i) line_art[i] = loops[i].fill == Fill::Outline;
  const std::vector<size_t> rep = components(loops.size(), c, line_art);
  std::map<size_t, std::vector<size_t>> members;
  for (size_t i = 0; i < loops.size(); ++i)
    if (line_art[i]) members[rep[i]].push_back(i);
  std::vector<SourceLoop> out;
  std::vector<bool> gone(loops.size(), false);
  size_t merged = 0;
  for (const auto& [r, group] : members) {
    if (group.size() == 1 && !c.self[group.front()]) continue;
    std::vector<const SourceLoop*> parts;
    for (size_t i : group) {
      parts.push_back(&loops[i]);
      gone[i] = true;
    }
    merged += group.size();
    for (SourceLoop& l : unite(parts)) out.push_back(std::move(l));
  }
  if (merged == 0) return 0;
  for (size_t i = 0; i < loops.size(); ++i)
    if (!gone[i]) out.push_back(std::move(loops[i]));
  loops = std::move(out);
  return merged;
}

// The first place where loops meet, for the warning.
Point first_contact(const cgal::Contacts& c) {
  if (!c.pairs.empty()) return c.pairs.front().at;
  for (size_t i = 0; i < c.self.size(); ++i)
    if (c.self[i]) return c.self_at[i];
  return {};
}

// find_contacts on the loops' points, lent to it and given back rather than copied.
cgal::Contacts contacts_of(std::vector<SourceLoop>& loops) {
  std::vector<Polyline> rings;
  rings.reserve(loops.size());
  for (SourceLoop& l : loops) rings.push_back(std::move(l.points));
  cgal::Contacts c = cgal::find_contacts(rings);
  for (size_t i = 0; i < loops.size(); ++i) loops[i].points = std::move(rings[i]);
  return c;
}

}  // namespace

Polyline snap_small_self_crossings(const Polyline& ring, double tol) {
  std::vector<cgal::WindingLoop> result =
      cgal::winding_boundary({counter_clockwise(ring)}, WindingRule::Positive);
  if (result.size() != 1 || result.front().points.size() < 3) return {};
  std::vector<cgal::Segment> edges;
  const Polyline& r = result.front().points;
  for (size_t i = 0; i < r.size(); ++i) edges.push_back({r[i], r[(i + 1) % r.size()]});
  const cgal::SegmentTree tree(std::move(edges));
  for (Point p : ring)
    if (tree.nearest(p).distance > tol) return {};
  return std::move(result.front().points);
}

Resolution resolve_loops(std::vector<SourceLoop> loops, LoopMode mode, const Tolerances& tol) {
  Resolution res;
  const double eps = merge_eps(tol);
  for (SourceLoop& l : loops) remove_duplicate_points(l.points, eps);
  // Loops of fewer than three points are build_outline's to refuse.
  const bool degenerate = std::any_of(loops.begin(), loops.end(),
                                      [](const SourceLoop& l) { return l.points.size() < 3; });
  if (degenerate) {
    res.loops = std::move(loops);
    return res;
  }
  cgal::Contacts contacts = contacts_of(loops);
  bool snapped = false;
  for (size_t i = 0; i < loops.size(); ++i) {
    if (!contacts.self[i]) continue;
    Polyline fixed = snap_small_self_crossings(loops[i].points, tol.join);
    if (fixed.empty()) continue;
    res.warnings.push_back(loop_name(i, loops[i].origin) + " crosses itself by less than the join tolerance near " +
                           at_text(contacts.self_at[i]) + ": snapped into a simple loop");
    loops[i].points = std::move(fixed);
    snapped = true;
  }
  if (snapped) contacts = contacts_of(loops);

  const bool filled = std::any_of(loops.begin(), loops.end(),
                                  [](const SourceLoop& l) { return l.fill != Fill::Outline; });
  const bool touching = !contacts.pairs.empty() ||
                        std::find(contacts.self.begin(), contacts.self.end(), true) != contacts.self.end();
  // Without contacts the filled region's loops are some of these, whole: they meet no more.
  res.loops_meet = !contacts.none();
  if (mode == LoopMode::AsDrawn || (!filled && !touching)) {
    res.loops = std::move(loops);
    return res;
  }
  const size_t before = loops.size();
  const size_t merged = unite_crossing_line_art(loops, contacts);
  if (filled) loops = filled_region(std::move(loops), contacts.none() ? cgal::RingContacts::None : cgal::RingContacts::Unknown);
  if (touching) {
    res.warnings.push_back("merged " + std::to_string(touching && merged == 0 ? before : merged) +
                           " loops that cross or touch (first near " + at_text(first_contact(contacts)) +
                           ") into the filled region: " + std::to_string(loops.size()) + " loops in all");
  }
  // Exact crossing points rounded to double can land on a neighbour, and the region can touch
  // itself. Not without contacts: its loops are some of these, whole, and meet nowhere.
  if (!contacts.none()) {
    for (SourceLoop& l : loops) remove_duplicate_points(l.points, eps);
    separate_pinches(loops, kPinchPullback * tol.join);
  }
  res.loops = std::move(loops);
  return res;
}

}  // namespace kerf::geometry
