// The SVG reader's element context: one Node per element svg++ visits (the root <svg> and every
// element below it, `use` copies included), and Shared, the state of one file. A Node takes
// svg++'s events (transform, the properties it keeps, path commands in absolute coordinates)
// into subpaths in its own user space; when the element ends it decides what is drawn and hands
// the closed subpaths, in mm, to Shared::pieces (emit.cpp).
// It does NOT configure svg++ (traversal.hpp) or chain pieces into loops (finish_outline).
// Private to the SVG reader.
//
// The one context type for every element: fewer svg++ instantiations, faster compile.
// Its parts: node.cpp (events, what is drawn), emit.cpp (flattening to mm), traversal.cpp
// (`use`).
#pragma once

#include <libxml/tree.h>

#include <boost/array.hpp>
#include <cstddef>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

// svg++ comes in as a SYSTEM include directory, so its own warnings are silenced already.
#include <svgpp/definitions.hpp>
#include <svgpp/factory/unitless_length.hpp>

#include "formats/drawing.hpp"
#include "formats/svg/affine.hpp"
#include "formats/svg/element.hpp"
#include "formats/svg/viewport.hpp"
#include "geometry/point_budget.hpp"

namespace kerf::formats::svg {

using geometry::Piece;
using geometry::Point;
using geometry::Polyline;

// ---------------------------------------------------------------------------------------
// State shared by every element of one file.

struct Tally {
  size_t count = 0;
  std::string first;  // the first element of the kind, to point at
};

struct Shared {
  std::string file;
  const ReadOptions* options = nullptr;
  Frame frame;
  svgpp::factory::length::unitless<> lengths;
  std::unordered_map<std::string, xmlNode*> ids;
  std::vector<Piece> pieces;
  std::map<std::string, Tally> skipped;  // warning text -> how often, in a stable order
  std::vector<xmlNode*> use_stack;       // `use` references being expanded
  size_t elements = 0;
  size_t filled_elements = 0;  // numbers the filled elements' loop groups
  size_t empty_subpaths = 0;
  geometry::PointBudget points;  // every subpath flattens against it, `use` copies included
  // describe() per drawn element, kept: a `use` fan-out draws one element many times, and
  // finding its start line scans back along the line (a one-line file: the whole file).
  std::unordered_map<const xmlNode*, std::string> descriptions;

  const std::string& described(xmlNode* node) {
    auto [it, added] = descriptions.try_emplace(node);
    if (added) it->second = describe(node);
    return it->second;
  }

  void skip(const std::string& kind, xmlNode* node) {
    Tally& t = skipped[kind];
    if (t.count++ == 0 && node) t.first = describe(node);
  }
};

// A curve command of a subpath, in the element's own coordinates (absolute). Lines have none:
// a line is its end point alone.
struct Curve {
  enum Kind { Quad, Cubic, Arc } kind = Quad;
  Point p1, p2;
  // Arcs in centre form (after svg++ corrected out-of-range radii).
  Point centre;
  double rx = 0, ry = 0, phi = 0, theta = 0, sweep = 0;
};

// One subpath as absolute commands: where it starts and where each command ends, and the curves
// among them. A `d` of 10^6 lines is 16 MB of points, not 10^6 curve-sized records (112 MB,
// grown and copied); without curves the points are the flattened subpath as they stand.
struct Subpath {
  std::vector<Point> points;  // the start, then the end of each command, in order
  struct CurveAt {
    size_t end;  // index in `points` of the curve's end (its start is the point before)
    Curve curve;
  };
  std::vector<CurveAt> curves;  // in command order
  bool closed = false;
};

// ---------------------------------------------------------------------------------------
// Use: Node root(shared, root_element); then svg++ (traversal.hpp) makes the others.

class Node {
 public:
  // The root <svg>.
  Node(Shared& shared, xmlNode* xml) : shared_(&shared), xml_(xml) { count(); }

  // Every other element (svgpp::factory::context::on_stack_with_xml_element).
  Node(Node& parent, xmlNode* const& xml);

  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  // --- svg++ events: transform, lengths, properties --------------------------------------

  void transform_matrix(const boost::array<double, 6>& m);

  const svgpp::factory::length::unitless<>& length_factory() const { return shared_->lengths; }

  void set(svgpp::tag::attribute::display, svgpp::tag::value::none) { hidden_ = true; }
  template <class V>
  void set(svgpp::tag::attribute::display, const V&) { hidden_ = false; }

  void set(svgpp::tag::attribute::visibility, svgpp::tag::value::hidden) { invisible_ = true; }
  void set(svgpp::tag::attribute::visibility, svgpp::tag::value::collapse) { invisible_ = true; }
  void set(svgpp::tag::attribute::visibility, svgpp::tag::value::visible) { invisible_ = false; }
  template <class V>
  void set(svgpp::tag::attribute::visibility, const V&) {}  // inherit: keep the parent's

  void set(svgpp::tag::attribute::clip_path, svgpp::tag::value::none) { clipped_ = false; }
  void set(svgpp::tag::attribute::clip_path, svgpp::tag::value::inherit) {}
  template <class... A>
  void set(svgpp::tag::attribute::clip_path, const A&...) { clipped_ = true; }

  void set(svgpp::tag::attribute::mask, svgpp::tag::value::none) { masked_ = false; }
  void set(svgpp::tag::attribute::mask, svgpp::tag::value::inherit) {}
  template <class... A>
  void set(svgpp::tag::attribute::mask, const A&...) { masked_ = true; }

  // Fill and fill-rule, inherited: whether the element's subpaths are a filled region.
  void set(svgpp::tag::attribute::fill, svgpp::tag::value::none) { unfilled_ = true; }
  void set(svgpp::tag::attribute::fill, svgpp::tag::value::inherit) {}
  template <class... A>
  void set(svgpp::tag::attribute::fill, const A&...) { unfilled_ = false; }
  void set(svgpp::tag::attribute::fill_rule, svgpp::tag::value::evenodd) { evenodd_ = true; }
  void set(svgpp::tag::attribute::fill_rule, svgpp::tag::value::nonzero) { evenodd_ = false; }
  void set(svgpp::tag::attribute::fill_rule, svgpp::tag::value::inherit) {}

  // `use` placement.
  void set(svgpp::tag::attribute::x, double v) { use_x_ = v; }
  void set(svgpp::tag::attribute::y, double v) { use_y_ = v; }

  template <class Range>
  void set_text(const Range&) {}

  // --- svg++ path events (absolute coordinates, no shorthands: see PathPolicy) -------------

  void path_move_to(double x, double y, svgpp::tag::coordinate::absolute);

  void path_line_to(double x, double y, svgpp::tag::coordinate::absolute);

  void path_quadratic_bezier_to(double x1, double y1, double x, double y,
                                svgpp::tag::coordinate::absolute);

  void path_cubic_bezier_to(double x1, double y1, double x2, double y2, double x, double y,
                            svgpp::tag::coordinate::absolute);

  void path_elliptical_arc_to(double rx, double ry, double x_axis_rotation, bool large_arc,
                              bool sweep, double x, double y, svgpp::tag::coordinate::absolute);

  void path_close_subpath();

  void path_exit() {}

  // --- element end -------------------------------------------------------------------------

  bool descend() const { return !hidden_ && skip_kind_.empty(); }

  void on_exit_element();

  // For the error policy.
  InputError error(const std::string& reason) const;
  Shared& shared() const { return *shared_; }
  xmlNode* xml() const { return xml_; }

 private:
  void count();

  Point checked(double x, double y) const;

  // A command ending at `end`, with its curve if it is not a line.
  void add(Point end, const Curve* curve = nullptr);

  // How an element's subpaths become pieces (emit.cpp).
  struct Style {
    bool filled = false;  // a region under its fill rule, not line art
    geometry::Fill fill = geometry::Fill::Outline;
    int group = -1;  // the filled element's loop group
  };
  void emit();
  void map_to_mm(Polyline& points, const Affine& to_mm) const;
  void hand_over(const Subpath& sp, Point local_front, Point local_back, Polyline mm,
                 const std::string& origin, const Style& style);
  void load_use();  // traversal.cpp

  Shared* shared_;
  xmlNode* xml_;
  Affine ctm_;  // element user space -> root user space
  bool hidden_ = false;     // display:none on this element
  bool invisible_ = false;  // visibility, inherited
  bool clipped_ = false;
  bool masked_ = false;
  bool unfilled_ = false;  // fill="none" (inherited): the subpaths are line art
  bool evenodd_ = false;   // fill-rule (inherited)
  std::string skip_kind_;
  double use_x_ = 0, use_y_ = 0;
  Point current_;
  std::vector<Subpath> subpaths_;
};

}  // namespace kerf::formats::svg
