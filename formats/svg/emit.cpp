// Node::emit: an element's subpaths flattened and mapped to mm, then handed to Shared::pieces
// as closed loops (filled elements, and closed line art) or open chains (line art with
// --open-chains skip); an open subpath of line art is otherwise an error naming the element.
// Curves are flattened in the element's own coordinates to tol.chord over the stretch of its
// transform into mm (the rule in svg_reader.cpp's header). It does NOT decide whether an element
// is drawn (Node::on_exit_element) or chain pieces into loops (finish_outline).
#include <algorithm>
#include <cmath>

#include "formats/svg/node.hpp"
#include "formats/svg/text.hpp"
#include "geometry/flatten.hpp"

namespace kerf::formats::svg {
namespace {

// A circular arc of the larger radius, squeezed along the other axis into the ellipse: the
// squeeze never lengthens anything, so chords stay within local_tol. (geometry::flatten_ellipse
// sizes its steps for the tightest radius b^2/a, which lets the chord error at the ends of the
// major axis grow to tol * (a/b)^2.)
Polyline flatten_elliptical_arc(const Curve& s, double local_tol, geometry::PointBudget& budget) {
  const double r = std::max(s.rx, s.ry);
  const double c = std::cos(s.phi), sn = std::sin(s.phi);
  const double kx = s.rx / r, ky = s.ry / r;
  const Affine squeeze{c * kx, sn * kx, -sn * ky, c * ky, s.centre.x, s.centre.y};
  Polyline part = geometry::flatten_arc({0, 0}, r, s.theta, s.sweep, local_tol, budget);
  for (Point& q : part) q = squeeze.apply(q);
  return part;
}

Polyline flatten_curve(Point from, const Curve& c, Point end, double local_tol,
                       geometry::PointBudget& budget) {
  switch (c.kind) {
    case Curve::Quad: return geometry::flatten_quadratic(from, c.p1, end, local_tol, budget);
    case Curve::Cubic: return geometry::flatten_cubic(from, c.p1, c.p2, end, local_tol, budget);
    case Curve::Arc: break;
  }
  return flatten_elliptical_arc(c, local_tol, budget);
}

// The subpath as a polyline in the element's user space, each command ending exactly where the
// next starts; every point counted against the file's budget before it is stored (the lines
// between two curves at once: the same total, the same error). Takes the subpath's points.
Polyline flatten_subpath(Subpath& sp, double local_tol, geometry::PointBudget& budget) {
  const std::vector<Point>& pts = sp.points;
  if (sp.curves.empty()) {
    budget.take(static_cast<double>(pts.size()));
    return std::move(sp.points);
  }
  Polyline local;
  local.reserve(pts.size());
  size_t done = 0;  // points of `pts` in `local`
  for (const Subpath::CurveAt& at : sp.curves) {
    budget.take(static_cast<double>(at.end - done));
    local.insert(local.end(), pts.begin() + static_cast<std::ptrdiff_t>(done),
                 pts.begin() + static_cast<std::ptrdiff_t>(at.end));
    Polyline part = flatten_curve(local.back(), at.curve, pts[at.end], local_tol, budget);
    part.back() = pts[at.end];  // exactly where the next command starts
    local.insert(local.end(), part.begin() + 1, part.end());
    done = at.end + 1;
  }
  budget.take(static_cast<double>(pts.size() - done));
  local.insert(local.end(), pts.begin() + static_cast<std::ptrdiff_t>(done), pts.end());
  return local;
}

}  // namespace

// Flattens the element's subpaths and hands the closed ones to Shared::pieces.
void Node::emit() {
  const Frame& fr = shared_->frame;
  const Affine to_mm = Affine{fr.sx, 0, 0, -fr.sy, 0, 0} * ctm_;
  const double stretch = to_mm.stretch();
  if (!std::isfinite(stretch) || !std::isfinite(to_mm.det()))
    throw error("transform scales beyond what a number holds");
  if (to_mm.det() == 0) {
    shared_->skip("elements with a degenerate transform (scale 0) draw nothing", xml_);
    return;
  }
  const double local_tol = shared_->options->tol.chord / stretch;

  // A filled element is a region (SVG fills an open subpath as if closed); fill="none" makes
  // its subpaths line art, nested by depth like a DXF's loops.
  Style style;
  style.filled = !unfilled_ && local_name(xml_) != "line" &&  // a line has no inside
                 shared_->options->loops == geometry::LoopMode::Region;
  style.fill = !style.filled ? geometry::Fill::Outline
               : evenodd_    ? geometry::Fill::EvenOdd
                             : geometry::Fill::NonZero;
  style.group = style.filled ? static_cast<int>(shared_->filled_elements++) : -1;

  const std::string& where = shared_->described(xml_);
  int index = 0;
  for (Subpath& sp : subpaths_) {
    ++index;
    const std::string origin =
        subpaths_.size() > 1 ? where + ", subpath " + std::to_string(index) : where;
    Polyline points;
    try {
      points = flatten_subpath(sp, local_tol, shared_->points);
    } catch (const geometry::PointLimitError& e) {
      throw InputError(shared_->file, origin, e.what());
    }
    const Point local_front = points.front(), local_back = points.back();
    map_to_mm(points, to_mm);
    hand_over(sp, local_front, local_back, std::move(points), origin, style);
  }
}

// The polyline mapped to mm in place; a point beyond tol.max_coordinate is an error.
void Node::map_to_mm(Polyline& points, const Affine& to_mm) const {
  const geometry::Tolerances& tol = shared_->options->tol;
  for (Point& p : points) {
    const Point q = to_mm.apply(p);
    if (!geometry::is_finite(q) || std::abs(q.x) > tol.max_coordinate ||
        std::abs(q.y) > tol.max_coordinate)
      throw error("coordinate " + fmt(p) + " is absurdly large: it maps beyond " +
                  fmt(tol.max_coordinate) + " mm");
    p = q;
  }
}

// One flattened subpath to Shared::pieces: skipped when it draws nothing, closed when it ends
// within tol.join of its start or is filled, an open chain or an error otherwise.
void Node::hand_over(const Subpath& sp, Point local_front, Point local_back, Polyline mm,
                     const std::string& origin, const Style& style) {
  const geometry::Tolerances& tol = shared_->options->tol;
  const bool draws = std::any_of(mm.begin(), mm.end(), [&](Point q) {
    return geometry::distance(q, mm.front()) > tol.join;
  });
  if (!draws) {
    ++shared_->empty_subpaths;
    return;
  }
  const double gap = geometry::distance(mm.front(), mm.back());
  const bool skip_open = shared_->options->open_chains == OpenChains::Skip;
  if (!sp.closed && gap > tol.join && !style.filled && skip_open) {
    shared_->pieces.push_back({std::move(mm), origin});  // chained, or skipped with a warning
    return;
  }
  if (!sp.closed && gap > tol.join && !style.filled) {
    throw InputError(shared_->file, origin,
                     "open subpath: its ends " + fmt(mm.front()) + " and " + fmt(mm.back()) +
                         " mm (user units " + fmt(ctm_.apply(local_front)) + " and " +
                         fmt(ctm_.apply(local_back)) + ") are " + fmt(gap) +
                         " mm apart, more than the join tolerance " + fmt(tol.join) +
                         " mm; close it with Z");
  }
  // Closed: the last point repeats the first, so chaining takes it as a loop on its own.
  if (gap <= tol.join) mm.back() = mm.front();
  else mm.push_back(mm.front());
  shared_->pieces.push_back({std::move(mm), origin, style.fill, style.group});
}

}  // namespace kerf::formats::svg
