#include "formats/svg/node.hpp"

#include <cmath>
#include <numbers>

#include <svgpp/utility/arc_endpoint_to_center.hpp>

#include "formats/svg/text.hpp"

namespace kerf::formats::svg {
namespace {

// Guards against `use` chains that multiply the drawing beyond reason ("billion laughs").
constexpr size_t kMaxElements = 1'000'000;

}  // namespace

Node::Node(Node& parent, xmlNode* const& xml)
    : shared_(parent.shared_), xml_(xml), ctm_(parent.ctm_), invisible_(parent.invisible_),
      unfilled_(parent.unfilled_), evenodd_(parent.evenodd_) {
  count();
  const std::string name = local_name(xml_);
  if (name == "text" || name == "image" || name == "foreignObject" || name == "switch")
    skip_kind_ = "<" + name + ">";
  if (name == "svg" && (xmlHasProp(xml_, BAD_CAST "viewBox") || xmlHasProp(xml_, BAD_CAST "x") ||
                        xmlHasProp(xml_, BAD_CAST "y")))
    shared_->skip("nested <svg> viewport not applied (its content is drawn in the parent's "
                  "user space)", xml_);
  if (name == "symbol" && xmlHasProp(xml_, BAD_CAST "viewBox"))
    shared_->skip("<symbol> viewBox not applied", xml_);
}

void Node::count() {
  if (++shared_->elements > kMaxElements)
    throw InputError(shared_->file, describe(xml_),
                     "more than " + std::to_string(kMaxElements) +
                         " elements to draw (do `use` references multiply the drawing?)");
}

InputError Node::error(const std::string& reason) const {
  return InputError(shared_->file, describe(xml_), reason);
}

// --- svg++ events ------------------------------------------------------------------------

void Node::transform_matrix(const boost::array<double, 6>& m) {
  const Affine t{m[0], m[1], m[2], m[3], m[4], m[5]};
  if (!t.finite()) throw error("transform has a number that is not finite");
  ctm_ = ctm_ * t;
}

void Node::path_move_to(double x, double y, svgpp::tag::coordinate::absolute) {
  const Point p = checked(x, y);
  subpaths_.push_back({{p}, {}, false});
  current_ = p;
}

void Node::path_line_to(double x, double y, svgpp::tag::coordinate::absolute) {
  add(checked(x, y));
}

void Node::path_quadratic_bezier_to(double x1, double y1, double x, double y,
                                    svgpp::tag::coordinate::absolute) {
  Curve c;
  c.kind = Curve::Quad;
  c.p1 = checked(x1, y1);
  add(checked(x, y), &c);
}

void Node::path_cubic_bezier_to(double x1, double y1, double x2, double y2, double x, double y,
                                svgpp::tag::coordinate::absolute) {
  Curve c;
  c.kind = Curve::Cubic;
  c.p1 = checked(x1, y1);
  c.p2 = checked(x2, y2);
  add(checked(x, y), &c);
}

void Node::path_elliptical_arc_to(double rx, double ry, double x_axis_rotation, bool large_arc,
                                  bool sweep, double x, double y, svgpp::tag::coordinate::absolute) {
  const Point end = checked(x, y);
  if (!std::isfinite(rx) || !std::isfinite(ry) || !std::isfinite(x_axis_rotation))
    throw error("arc has a number that is not finite");
  rx = std::abs(rx);
  ry = std::abs(ry);
  const Point from = current_;
  // SVG F.6.2: coincident ends draw nothing, a zero radius draws a straight line.
  if (from == end) return;
  if (rx == 0 || ry == 0) {
    add(end);
    return;
  }
  const double phi = x_axis_rotation * std::numbers::pi / 180.0;
  double cx = 0, cy = 0, t1 = 0, t2 = 0;
  svgpp::arc_endpoint_to_center(from.x, from.y, end.x, end.y, rx, ry, phi, large_arc, sweep, cx,
                                cy, t1, t2);
  double d = t2 - t1;
  if (sweep && d < 0) d += 2 * std::numbers::pi;
  if (!sweep && d > 0) d -= 2 * std::numbers::pi;
  Curve c;
  c.kind = Curve::Arc;
  c.centre = {cx, cy};
  c.rx = rx;
  c.ry = ry;
  c.phi = phi;
  c.theta = t1;
  c.sweep = d;
  if (!geometry::is_finite(c.centre) || !std::isfinite(d)) throw error("arc cannot be drawn");
  add(end, &c);
}

void Node::path_close_subpath() {
  if (subpaths_.empty()) return;
  subpaths_.back().closed = true;
  current_ = subpaths_.back().points.front();
}

Point Node::checked(double x, double y) const {
  if (!std::isfinite(x) || !std::isfinite(y))
    throw error("coordinate is not a finite number: (" + fmt(x) + ", " + fmt(y) + ")");
  return {x, y};
}

void Node::add(Point end, const Curve* curve) {
  // A drawing command right after Z (or with no M, which svg++ rejects) starts a new
  // subpath at the current point.
  if (subpaths_.empty() || subpaths_.back().closed) subpaths_.push_back({{current_}, {}, false});
  Subpath& sp = subpaths_.back();
  if (curve) sp.curves.push_back({sp.points.size(), *curve});
  sp.points.push_back(end);
  current_ = end;
}

// --- element end ---------------------------------------------------------------------------

// What is drawn: nothing for hidden, skipped-kind, zero-size and invisible elements (each
// counted for a warning); a `use` draws its reference; a shape emits its subpaths.
void Node::on_exit_element() {
  if (hidden_) {
    shared_->skip("hidden elements (display:none) skipped with their content", xml_);
    return;
  }
  if (!skip_kind_.empty()) {
    if (!invisible_) shared_->skip(skip_kind_ + " elements skipped: only shapes are cut", xml_);
    return;
  }
  const bool drawn = !subpaths_.empty();
  if (clipped_) shared_->skip("clip-path ignored (the whole shape is cut)", xml_);
  if (masked_) shared_->skip("mask ignored (the whole shape is cut)", xml_);
  if (local_name(xml_) == "use") {
    load_use();
    return;
  }
  if (!drawn) {
    // SVG draws nothing for a basic shape of zero size (r, rx, ry, width or height 0); say so,
    // or "no closed outline" would not say why (tests/bad/svg/zero_radius_circle.svg).
    const std::string name = local_name(xml_);
    if (name == "circle" || name == "ellipse" || name == "rect")
      shared_->skip("shapes of zero size (r, rx, ry, width or height 0) draw nothing", xml_);
    return;
  }
  if (invisible_) {
    shared_->skip("invisible shapes (visibility:hidden) skipped", xml_);
    return;
  }
  emit();
}

}  // namespace kerf::formats::svg
