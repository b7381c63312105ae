// SVG reader: libxml2 parses, svg++ walks the tree, parses path data, transforms and basic
// shapes, and hands us absolute path commands; we flatten, map to mm and build the Outline.
//
// Mapping (docs/design.md, Conventions): a point (x, y) in the root <svg>'s user space becomes
// (x·s, −y·s) mm, where s is mm per user unit. It is a flip about the user-space origin with
// no page-height offset, so a drawing symmetric about y = 0 looks the same as its DXF.
// The viewBox origin and its alignment move the page, not the parts: they are not applied.
//
// s (the units rule): with a viewBox and an absolute width and/or height, s = width /
// viewBox width (or height / viewBox height). If both are given and disagree, the usual
// preserveAspectRatio rule decides: "meet" (the default) takes the smaller, "slice" the
// larger, "none" scales x and y separately (with a warning). Without a viewBox, or without an
// absolute width/height (missing, %, em, ex), one user unit is one px = 25.4/96 mm.
// Drawing::units says which rule applied.
//
// What is drawn: path, rect, circle, ellipse, polygon, polyline, line (a line is always open,
// so it is an error like any open subpath), inside svg, g, a, and use (which draws a copy of
// the element it references, shifted by x, y). Not drawn: <defs>, <symbol> (unless used),
// clipPath, mask, marker and pattern content, metadata and foreign namespaces (Inkscape's
// sodipodi:namedview). Elements with display:none (attribute or style; how Inkscape hides
// layers) are skipped with their children; visibility:hidden shapes are skipped too. Text,
// images, foreignObject and switch are skipped, and clip-path/mask attributes and <style>
// sheets ignored, each with one warning per kind and a count: the outline comes from shapes.
//
// Each subpath is a loop on its own: closed by Z, or by ending within tol.join of its start.
// A filled element (any fill but none, inherited; SVG's default is black) is a region under
// its fill-rule: its open subpaths are closed as SVG fills them, and geometry/region.hpp
// unites the regions of all elements. With fill="none" the subpaths are line art: any open
// one is an error naming the element (or, with --open-chains skip, a chain to skip). Subpaths that draw nothing (a
// trailing "m 0 0", "M x y" alone) are skipped with a warning. Curves are flattened in the
// element's own coordinates to tol.chord divided by the largest stretch of the element's
// full transform into mm, so the chord error in mm stays within tol.chord even under
// non-uniform scales and skews.
#include <libxml/parser.h>
#include <libxml/tree.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <locale>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

// svg++ comes in as a SYSTEM include directory, so its own warnings are silenced already.
#include <svgpp/policy/xml/libxml2.hpp>
#include <svgpp/svgpp.hpp>
#include <svgpp/utility/arc_endpoint_to_center.hpp>

#include "formats/readers.hpp"
#include "formats/size_limit.hpp"
#include "geometry/flatten.hpp"

namespace kerf::formats {
namespace {

using geometry::Piece;
using geometry::Point;
using geometry::Polyline;

constexpr const char* kSvgNamespace = "http://www.w3.org/2000/svg";
constexpr double kMmPerPx = 25.4 / 96.0;
// Guards against `use` chains that multiply the drawing beyond reason ("billion laughs").
constexpr size_t kMaxElements = 1'000'000;
constexpr int kMaxUseDepth = 32;
// libxml2 is run with XML_PARSE_HUGE (a 10^6-vertex outline is ~20 MB in one path
// attribute, past libxml2's 10 MB default), so kerf sets its own limits instead
// (docs/formats.md): the file size (kMaxSvgBytes, size_limit.hpp, checked before the file is
// read and again on its bytes), and the element nesting depth, which bounds the recursion of
// scan() and svg++'s traversal (libxml2's own HUGE depth limit is 2048).
constexpr int kMaxElementDepth = 256;

// ---------------------------------------------------------------------------------------
// Small text helpers.

std::string fmt(double v) {
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s.precision(6);
  s << v;
  return s.str();
}

std::string fmt(Point p) { return "(" + fmt(p.x) + ", " + fmt(p.y) + ")"; }

std::string trim(std::string s) {
  const char* ws = " \t\r\n\f\v";
  const size_t b = s.find_first_not_of(ws);
  if (b == std::string::npos) return "";
  const size_t e = s.find_last_not_of(ws);
  return s.substr(b, e - b + 1);
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// An attribute's value as text (no namespace), or nullopt when absent.
std::optional<std::string> attribute(xmlNode* node, const char* name) {
  xmlChar* v = xmlGetNoNsProp(node, reinterpret_cast<const xmlChar*>(name));
  if (!v) return std::nullopt;
  std::string s(reinterpret_cast<const char*>(v));
  xmlFree(v);
  return s;
}

std::optional<std::string> ns_attribute(xmlNode* node, const char* name, const char* ns) {
  xmlChar* v = xmlGetNsProp(node, reinterpret_cast<const xmlChar*>(name),
                            reinterpret_cast<const xmlChar*>(ns));
  if (!v) return std::nullopt;
  std::string s(reinterpret_cast<const char*>(v));
  xmlFree(v);
  return s;
}

std::string local_name(xmlNode* node) { return reinterpret_cast<const char*>(node->name); }

bool in_svg_namespace(xmlNode* node) {
  return node->ns && node->ns->href &&
         std::strcmp(reinterpret_cast<const char*>(node->ns->href), kSvgNamespace) == 0;
}

// The file's text, hung on xmlDoc::_private so that describe() can find start-tag lines.
struct SourceText {
  const std::string* bytes = nullptr;
  std::vector<size_t> line_starts;  // offset of each line's first byte

  explicit SourceText(const std::string& b) : bytes(&b) {
    line_starts.push_back(0);
    for (size_t i = 0; i < b.size(); ++i)
      if (b[i] == '\n') line_starts.push_back(i + 1);
  }
};

// xmlGetLineNo gives the line where a start tag ends; Inkscape writes one attribute per line,
// so people look for the line with "<path". Attribute values cannot hold a raw '<', so the
// nearest "<name" before the end of that line is the tag's start.
long start_line(xmlNode* node) {
  const long end_line = xmlGetLineNo(node);
  const auto* src = node->doc ? static_cast<const SourceText*>(node->doc->_private) : nullptr;
  if (!src || end_line < 1 || static_cast<size_t>(end_line) > src->line_starts.size())
    return end_line;
  const std::string& text = *src->bytes;
  const size_t line_end = static_cast<size_t>(end_line) < src->line_starts.size()
                              ? src->line_starts[static_cast<size_t>(end_line)]
                              : text.size();
  std::string qname = "<";
  if (node->ns && node->ns->prefix) qname += reinterpret_cast<const char*>(node->ns->prefix) + std::string(":");
  qname += local_name(node);
  for (size_t pos = line_end; pos > 0;) {
    const size_t at = text.rfind(qname, pos - 1);
    if (at == std::string::npos) break;
    const size_t after = at + qname.size();
    if (after < text.size() && (std::isspace(static_cast<unsigned char>(text[after])) ||
                                text[after] == '/' || text[after] == '>')) {
      const auto it = std::upper_bound(src->line_starts.begin(), src->line_starts.end(), at);
      return static_cast<long>(it - src->line_starts.begin());
    }
    pos = at;
  }
  return end_line;
}

// How errors and warnings name an element: its id if it has one, always its tag and line.
std::string describe(xmlNode* node) {
  std::string s = "<" + local_name(node);
  if (auto id = attribute(node, "id")) s += " id=\"" + *id + "\"";
  return s + "> at line " + std::to_string(start_line(node));
}

std::string clip(const std::string& s, size_t n = 60) {
  return s.size() <= n ? s : s.substr(0, n) + "...";
}

// ---------------------------------------------------------------------------------------
// The root <svg>'s size: width, height, viewBox, preserveAspectRatio.

struct Length {
  double value = 0;
  std::string unit;  // lower case, "" for none
  std::string text;  // as written
};

// Parses "<number><unit>" with the C locale whatever the process locale is.
std::optional<Length> parse_length(const std::string& raw) {
  const std::string t = trim(raw);
  Length l;
  l.text = t;
  const char* b = t.data();
  const char* e = b + t.size();
  if (b != e && *b == '+') ++b;
  auto [p, ec] = std::from_chars(b, e, l.value);
  if (ec != std::errc() || !std::isfinite(l.value)) return std::nullopt;
  l.unit = lower(trim(std::string(p, e)));
  return l;
}

std::optional<std::array<double, 4>> parse_viewbox(const std::string& raw) {
  std::array<double, 4> v{};
  const char* p = raw.data();
  const char* e = p + raw.size();
  for (int i = 0; i < 4; ++i) {
    while (p != e && (std::isspace(static_cast<unsigned char>(*p)) || *p == ',')) ++p;
    if (p != e && *p == '+') ++p;
    auto [q, ec] = std::from_chars(p, e, v[i]);
    if (ec != std::errc() || !std::isfinite(v[i])) return std::nullopt;
    p = q;
  }
  while (p != e && std::isspace(static_cast<unsigned char>(*p))) ++p;
  if (p != e) return std::nullopt;
  return v;
}

enum class Fit { Meet, Slice, None };

// preserveAspectRatio: only meet/slice/none matter, as alignment moves the page only.
Fit parse_fit(const std::string& raw) {
  std::istringstream in(raw);
  std::string tok;
  Fit fit = Fit::Meet;
  bool none = false;
  while (in >> tok) {
    if (tok == "none") none = true;
    else if (tok == "slice") fit = Fit::Slice;
  }
  return none ? Fit::None : fit;
}

struct Frame {
  double sx = kMmPerPx, sy = kMmPerPx;  // mm per user unit along x and y
  std::string units;                    // for Drawing::units
  double viewport_w = 0, viewport_h = 0;  // user units, for percentage lengths
  std::vector<std::string> warnings;
};

std::string unit_name(double s) {
  const std::pair<const char*, double> named[] = {{"mm", 1.0},          {"cm", 10.0},
                                                  {"in", 25.4},         {"pt", 25.4 / 72.0},
                                                  {"pc", 25.4 / 6.0},   {"px", kMmPerPx},
                                                  {"m", 1000.0}};
  for (auto [name, mm] : named)
    if (std::abs(s - mm) <= 1e-9 * mm) return name;
  return fmt(s) + " mm";
}

Frame root_frame(const std::string& file, xmlNode* root) {
  const std::string where = describe(root);
  Frame f;
  auto absolute = [&](const char* name) -> std::optional<Length> {
    auto raw = attribute(root, name);
    if (!raw) return std::nullopt;
    auto l = parse_length(*raw);
    if (!l) throw InputError(file, where, std::string("invalid ") + name + " \"" + clip(*raw) + "\"");
    if (l->unit == "%" || l->unit == "em" || l->unit == "ex") {
      f.warnings.push_back(std::string(name) + "=\"" + l->text +
                           "\" is not an absolute size; it does not set the scale");
      return std::nullopt;
    }
    const auto mm = mm_per_named_unit(l->unit.empty() ? "px" : l->unit);
    if (!mm || l->unit == "m" || l->unit == "ft" || l->unit == "inch")
      throw InputError(file, where, std::string("unknown unit in ") + name + " \"" + l->text + "\"");
    if (!(l->value > 0))
      throw InputError(file, where, std::string(name) + " \"" + l->text + "\" is not positive");
    l->value *= *mm;  // now mm
    return l;
  };
  const auto width = absolute("width");
  const auto height = absolute("height");

  std::optional<std::array<double, 4>> vb;
  std::string vb_text;
  if (auto raw = attribute(root, "viewBox")) {
    vb_text = trim(*raw);
    vb = parse_viewbox(*raw);
    if (!vb) throw InputError(file, where, "invalid viewBox \"" + clip(vb_text) + "\"");
    if (!((*vb)[2] > 0 && (*vb)[3] > 0))
      throw InputError(file, where, "viewBox width and height must be positive: \"" + vb_text + "\"");
  }

  std::string evidence;
  auto add = [&](const std::string& s) { evidence += (evidence.empty() ? "" : ", ") + s; };
  if (width) add("width=" + width->text);
  if (height) add("height=" + height->text);

  if (vb && (width || height)) {
    add("viewBox " + vb_text);
    const double sx = width ? width->value / (*vb)[2] : 0;
    const double sy = height ? height->value / (*vb)[3] : 0;
    if (!width || !height || std::abs(sx - sy) <= 1e-6 * std::max(sx, sy)) {
      f.sx = f.sy = width ? sx : sy;
    } else {
      const Fit fit = parse_fit(attribute(root, "preserveAspectRatio").value_or(""));
      if (fit == Fit::None) {
        f.sx = sx;
        f.sy = sy;
        f.warnings.push_back("width/height and viewBox differ in aspect and preserveAspectRatio "
                             "is none: x is scaled by " + fmt(sx) + " and y by " + fmt(sy) +
                             " mm per user unit");
        add("preserveAspectRatio none");
      } else {
        f.sx = f.sy = fit == Fit::Meet ? std::min(sx, sy) : std::max(sx, sy);
        f.warnings.push_back("width/height and viewBox differ in aspect (" + fmt(sx) + " vs " +
                             fmt(sy) + " mm per user unit); preserveAspectRatio " +
                             (fit == Fit::Meet ? "meet takes the smaller" : "slice takes the larger"));
        add(fit == Fit::Meet ? "preserveAspectRatio meet" : "preserveAspectRatio slice");
      }
    }
    f.viewport_w = (*vb)[2];
    f.viewport_h = (*vb)[3];
    f.units = unit_name(f.sx) + " (" + evidence + ")";
  } else {
    if (vb) {
      add("viewBox " + vb_text + " without width/height");
      f.viewport_w = (*vb)[2];
      f.viewport_h = (*vb)[3];
    } else if (width || height) {
      add("no viewBox");
      f.viewport_w = width ? width->value / kMmPerPx : 0;
      f.viewport_h = height ? height->value / kMmPerPx : 0;
    } else {
      add("no width/height");
    }
    f.units = "px (" + evidence + ": 1 user unit = 1 px = 25.4/96 mm)";
  }
  return f;
}

// ---------------------------------------------------------------------------------------
// Affine transforms, [a b c d e f] as SVG writes them: x' = a x + c y + e, y' = b x + d y + f.

struct Affine {
  double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;

  Affine operator*(const Affine& m) const {
    return {a * m.a + c * m.b, b * m.a + d * m.b, a * m.c + c * m.d,
            b * m.c + d * m.d, a * m.e + c * m.f + e, b * m.e + d * m.f + f};
  }
  Point apply(Point p) const { return {a * p.x + c * p.y + e, b * p.x + d * p.y + f}; }
  // Largest singular value of the linear part: the most any length is stretched.
  double stretch() const {
    const double s = a * a + b * b + c * c + d * d;
    const double det = a * d - b * c;
    return std::sqrt(0.5 * (s + std::sqrt(std::max(0.0, s * s - 4 * det * det))));
  }
  double det() const { return a * d - b * c; }
  bool finite() const {
    return std::isfinite(a) && std::isfinite(b) && std::isfinite(c) && std::isfinite(d) &&
           std::isfinite(e) && std::isfinite(f);
  }
};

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

  void skip(const std::string& kind, xmlNode* node) {
    Tally& t = skipped[kind];
    if (t.count++ == 0 && node) t.first = describe(node);
  }
};

// One subpath in the element's own coordinates, as absolute commands.
struct Segment {
  enum Kind { Line, Quad, Cubic, Arc } kind = Line;
  Point p1, p2, end;
  // Arcs in centre form (after svg++ corrected out-of-range radii).
  Point centre;
  double rx = 0, ry = 0, phi = 0, theta = 0, sweep = 0;
};

struct Subpath {
  Point start;
  std::vector<Segment> segments;
  bool closed = false;
};

// ---------------------------------------------------------------------------------------
// The one context type for every element: fewer svg++ instantiations, faster compile.

class Node {
 public:
  // The root <svg>.
  Node(Shared& shared, xmlNode* xml) : shared_(&shared), xml_(xml) { count(); }

  // Every other element (svgpp::factory::context::on_stack_with_xml_element).
  Node(Node& parent, xmlNode* const& xml)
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

  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  // --- svg++ events: transform, lengths, properties --------------------------------------

  void transform_matrix(const boost::array<double, 6>& m) {
    const Affine t{m[0], m[1], m[2], m[3], m[4], m[5]};
    if (!t.finite()) throw error("transform has a number that is not finite");
    ctm_ = ctm_ * t;
  }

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

  void path_move_to(double x, double y, svgpp::tag::coordinate::absolute) {
    const Point p = checked(x, y);
    subpaths_.push_back({p, {}, false});
    current_ = p;
  }

  void path_line_to(double x, double y, svgpp::tag::coordinate::absolute) {
    Segment s;
    s.kind = Segment::Line;
    s.end = checked(x, y);
    add(s);
  }

  void path_quadratic_bezier_to(double x1, double y1, double x, double y,
                                svgpp::tag::coordinate::absolute) {
    Segment s;
    s.kind = Segment::Quad;
    s.p1 = checked(x1, y1);
    s.end = checked(x, y);
    add(s);
  }

  void path_cubic_bezier_to(double x1, double y1, double x2, double y2, double x, double y,
                            svgpp::tag::coordinate::absolute) {
    Segment s;
    s.kind = Segment::Cubic;
    s.p1 = checked(x1, y1);
    s.p2 = checked(x2, y2);
    s.end = checked(x, y);
    add(s);
  }

  void path_elliptical_arc_to(double rx, double ry, double x_axis_rotation, bool large_arc,
                              bool sweep, double x, double y, svgpp::tag::coordinate::absolute) {
    const Point end = checked(x, y);
    if (!std::isfinite(rx) || !std::isfinite(ry) || !std::isfinite(x_axis_rotation))
      throw error("arc has a number that is not finite");
    rx = std::abs(rx);
    ry = std::abs(ry);
    const Point from = current_;
    // SVG F.6.2: coincident ends draw nothing, a zero radius draws a straight line.
    if (from == end) return;
    Segment s;
    s.end = end;
    if (rx == 0 || ry == 0) {
      s.kind = Segment::Line;
      add(s);
      return;
    }
    const double phi = x_axis_rotation * std::numbers::pi / 180.0;
    double cx = 0, cy = 0, t1 = 0, t2 = 0;
    svgpp::arc_endpoint_to_center(from.x, from.y, end.x, end.y, rx, ry, phi, large_arc, sweep, cx,
                                  cy, t1, t2);
    double d = t2 - t1;
    if (sweep && d < 0) d += 2 * std::numbers::pi;
    if (!sweep && d > 0) d -= 2 * std::numbers::pi;
    s.kind = Segment::Arc;
    s.centre = {cx, cy};
    s.rx = rx;
    s.ry = ry;
    s.phi = phi;
    s.theta = t1;
    s.sweep = d;
    if (!geometry::is_finite(s.centre) || !std::isfinite(d)) throw error("arc cannot be drawn");
    add(s);
  }

  void path_close_subpath() {
    if (subpaths_.empty()) return;
    subpaths_.back().closed = true;
    current_ = subpaths_.back().start;
  }

  void path_exit() {}

  // --- element end -------------------------------------------------------------------------

  bool descend() const { return !hidden_ && skip_kind_.empty(); }

  void on_exit_element();

  // For the error policy.
  InputError error(const std::string& reason) const {
    return InputError(shared_->file, describe(xml_), reason);
  }
  Shared& shared() const { return *shared_; }
  xmlNode* xml() const { return xml_; }

 private:
  void count() {
    if (++shared_->elements > kMaxElements)
      throw InputError(shared_->file, describe(xml_),
                       "more than " + std::to_string(kMaxElements) +
                           " elements to draw (do `use` references multiply the drawing?)");
  }

  Point checked(double x, double y) const {
    if (!std::isfinite(x) || !std::isfinite(y))
      throw error("coordinate is not a finite number: (" + fmt(x) + ", " + fmt(y) + ")");
    return {x, y};
  }

  void add(Segment s) {
    // A drawing command right after Z (or with no M, which svg++ rejects) starts a new
    // subpath at the current point.
    if (subpaths_.empty() || subpaths_.back().closed) subpaths_.push_back({current_, {}, false});
    subpaths_.back().segments.push_back(s);
    current_ = s.end;
  }

  void emit();
  void load_use();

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
  const geometry::Tolerances& tol = shared_->options->tol;
  const double local_tol = tol.chord / stretch;

  const std::string where = describe(xml_);
  // A filled element is a region (SVG fills an open subpath as if closed); fill="none" makes
  // its subpaths line art, nested by depth like a DXF's loops.
  const bool filled = !unfilled_ && local_name(xml_) != "line" &&  // a line has no inside
                      shared_->options->loops == geometry::LoopMode::Region;
  const geometry::Fill fill =
      !filled ? geometry::Fill::Outline : evenodd_ ? geometry::Fill::EvenOdd : geometry::Fill::NonZero;
  const int group = filled ? static_cast<int>(shared_->filled_elements++) : -1;
  const bool skip_open = shared_->options->open_chains == OpenChains::Skip;
  int index = 0;
  for (const Subpath& sp : subpaths_) {
    ++index;
    Polyline local{sp.start};
    for (const Segment& s : sp.segments) {
      const Point from = local.back();
      Polyline part;
      switch (s.kind) {
        case Segment::Line:
          local.push_back(s.end);
          continue;
        case Segment::Quad:
          part = geometry::flatten_quadratic(from, s.p1, s.end, local_tol);
          break;
        case Segment::Cubic:
          part = geometry::flatten_cubic(from, s.p1, s.p2, s.end, local_tol);
          break;
        case Segment::Arc: {
          // A circular arc of the larger radius, squeezed along the other axis into the
          // ellipse: the squeeze never lengthens anything, so chords stay within local_tol.
          // (geometry::flatten_ellipse sizes its steps for the tightest radius b^2/a, which
          // lets the chord error at the ends of the major axis grow to tol * (a/b)^2.)
          const double r = std::max(s.rx, s.ry);
          const double c = std::cos(s.phi), sn = std::sin(s.phi);
          const double kx = s.rx / r, ky = s.ry / r;
          const Affine squeeze{c * kx, sn * kx, -sn * ky, c * ky, s.centre.x, s.centre.y};
          part = geometry::flatten_arc({0, 0}, r, s.theta, s.sweep, local_tol);
          for (Point& q : part) q = squeeze.apply(q);
          break;
        }
      }
      part.back() = s.end;  // exactly where the next command starts
      local.insert(local.end(), part.begin() + 1, part.end());
    }

    Polyline mm;
    mm.reserve(local.size());
    for (Point p : local) {
      const Point q = to_mm.apply(p);
      if (!geometry::is_finite(q) || std::abs(q.x) > tol.max_coordinate ||
          std::abs(q.y) > tol.max_coordinate)
        throw error("coordinate " + fmt(p) + " is absurdly large: it maps beyond " +
                    fmt(tol.max_coordinate) + " mm");
      mm.push_back(q);
    }

    const std::string origin =
        subpaths_.size() > 1 ? where + ", subpath " + std::to_string(index) : where;
    const bool draws = std::any_of(mm.begin(), mm.end(), [&](Point q) {
      return geometry::distance(q, mm.front()) > tol.join;
    });
    if (!draws) {
      ++shared_->empty_subpaths;
      continue;
    }
    const double gap = geometry::distance(mm.front(), mm.back());
    if (!sp.closed && gap > tol.join && !filled && skip_open) {
      shared_->pieces.push_back({std::move(mm), origin});  // chained, or skipped with a warning
      continue;
    }
    if (!sp.closed && gap > tol.join && !filled) {
      throw InputError(shared_->file, origin,
                       "open subpath: its ends " + fmt(mm.front()) + " and " + fmt(mm.back()) +
                           " mm (user units " + fmt(ctm_.apply(local.front())) + " and " +
                           fmt(ctm_.apply(local.back())) + ") are " + fmt(gap) +
                           " mm apart, more than the join tolerance " + fmt(tol.join) +
                           " mm; close it with Z");
    }
    // Closed: the last point repeats the first, so chaining takes it as a loop on its own.
    if (gap <= tol.join) mm.back() = mm.front();
    else mm.push_back(mm.front());
    shared_->pieces.push_back({std::move(mm), origin, fill, group});
  }
}

// ---------------------------------------------------------------------------------------
// svg++ configuration.

struct PathPolicy {
  static const bool absolute_coordinates_only = true;
  static const bool no_ortho_line_to = true;
  static const bool no_quadratic_bezier_shorthand = true;  // svg++ reflects control points
  static const bool no_cubic_bezier_shorthand = true;
  static const bool quadratic_bezier_as_cubic = false;
  static const bool arc_as_cubic_bezier = false;  // we flatten true arcs to the tolerance
};

// Containers we descend into, shapes, and elements we only count as skipped.
using ProcessedElements = boost::mpl::set<
    svgpp::tag::element::svg, svgpp::tag::element::g, svgpp::tag::element::a,
    svgpp::tag::element::use_, svgpp::tag::element::path, svgpp::tag::element::rect,
    svgpp::tag::element::circle, svgpp::tag::element::ellipse, svgpp::tag::element::polygon,
    svgpp::tag::element::polyline, svgpp::tag::element::line, svgpp::tag::element::text,
    svgpp::tag::element::image, svgpp::tag::element::foreignObject,
    svgpp::tag::element::switch_>::type;

// `use` may also reference a symbol, which is not drawn where it is defined.
using ReferencedElements =
    boost::mpl::insert<ProcessedElements, svgpp::tag::element::symbol>::type;

using ProcessedAttributes = boost::mpl::fold<
    boost::mpl::vector<svgpp::tag::attribute::transform, svgpp::tag::attribute::display,
                       svgpp::tag::attribute::visibility, svgpp::tag::attribute::clip_path,
                       svgpp::tag::attribute::mask, svgpp::tag::attribute::fill,
                       svgpp::tag::attribute::fill_rule,
                       boost::mpl::pair<svgpp::tag::element::use_, svgpp::tag::attribute::x>,
                       boost::mpl::pair<svgpp::tag::element::use_, svgpp::tag::attribute::y>>,
    svgpp::traits::shapes_attributes_by_element,
    boost::mpl::insert<boost::mpl::_1, boost::mpl::_2>>::type;

struct ContextFactories {
  template <class ParentContext, class ElementTag>
  struct apply {
    using type = svgpp::factory::context::on_stack_with_xml_element<Node>;
  };
};

struct TraversalControl {
  static bool proceed_to_element_content(const Node& n) { return n.descend(); }
  static bool proceed_to_next_child(const Node&) { return true; }
  template <class XMLElement>
  static bool process_child(const Node&, const XMLElement&) { return true; }
};

template <class AttributeTag>
std::string attribute_label(AttributeTag) {
  return svgpp::attribute_name<char>::template get<AttributeTag>();
}

// Bad geometry is an InputError naming the element; what we do not draw is ignored.
struct ErrorPolicy {
  using context_type = Node;

  template <class XMLElement, class Name>
  static bool unknown_element(const Node& n, const XMLElement& el, const Name& name) {
    n.shared().skip("unknown element <" + std::string(boost::begin(name), boost::end(name)) + ">",
                    el);
    return true;
  }

  template <class... A>
  static bool unknown_attribute(const Node&, const A&...) { return true; }

  static bool unexpected_attribute(const Node&, svgpp::detail::attribute_id,
                                   svgpp::tag::source::attribute) {
    return true;
  }

  template <class XMLElement>
  static bool unexpected_element(const Node& n, const XMLElement& el) {
    n.shared().skip("<" + local_name(el) + "> where SVG does not allow it", el);
    return true;
  }

  template <class AttributeTag>
  static bool required_attribute_not_found(const Node& n, AttributeTag tag) {
    throw n.error("required attribute \"" + attribute_label(tag) + "\" is missing");
  }

  template <class AttributeTag>
  static bool negative_value(const Node& n, AttributeTag tag) {
    throw n.error("attribute \"" + attribute_label(tag) + "\" is negative");
  }

  template <class AttributeTag, class Value>
  static bool parse_failed(const Node& n, AttributeTag tag, const Value& value) {
    const std::string v(boost::begin(value), boost::end(value));
    if (is_property<AttributeTag>()) {
      // Values we only read to skip things: an odd one must not reject a drawing.
      n.shared().skip("unrecognised " + attribute_label(tag) + " values ignored", n.xml());
      return true;
    }
    throw n.error("invalid " + attribute_label(tag) + " \"" + clip(v) + "\"");
  }

  template <class AttributeTag>
  static constexpr bool is_property() {
    return std::is_same_v<AttributeTag, svgpp::tag::attribute::display> ||
           std::is_same_v<AttributeTag, svgpp::tag::attribute::visibility> ||
           std::is_same_v<AttributeTag, svgpp::tag::attribute::clip_path> ||
           std::is_same_v<AttributeTag, svgpp::tag::attribute::mask>;
  }
};

using Traversal = svgpp::document_traversal<
    svgpp::processed_elements<ProcessedElements>,
    svgpp::processed_attributes<ProcessedAttributes>,
    svgpp::context_factories<ContextFactories>,
    svgpp::error_policy<ErrorPolicy>,
    svgpp::document_traversal_control_policy<TraversalControl>,
    svgpp::path_policy<PathPolicy>,
    svgpp::length_policy<
        svgpp::policy::length::forward_to_method<Node, const svgpp::factory::length::unitless<>>>>;
// Transform events stay at svg++'s default (the whole list joined into transform_matrix):
// svg++ takes at most 8 named parameters, one of which it adds itself.

void Node::load_use() {
  auto href = ns_attribute(xml_, "href", "http://www.w3.org/1999/xlink");
  if (!href) href = attribute(xml_, "href");  // SVG 2
  const std::string ref = trim(href.value_or(""));
  if (ref.size() < 2 || ref[0] != '#') {
    shared_->skip("<use> without a local reference (#id) skipped", xml_);
    return;
  }
  auto it = shared_->ids.find(ref.substr(1));
  if (it == shared_->ids.end()) throw error("<use> refers to \"" + ref + "\", which is not in the file");
  xmlNode* target = it->second;
  for (xmlNode* up = xml_; up; up = up->parent)
    if (up == target) throw error("<use> refers to \"" + ref + "\", which contains it");
  if (std::find(shared_->use_stack.begin(), shared_->use_stack.end(), target) !=
      shared_->use_stack.end())
    throw error("<use> references form a cycle through \"" + ref + "\"");
  if (static_cast<int>(shared_->use_stack.size()) >= kMaxUseDepth)
    throw error("<use> references nest more than " + std::to_string(kMaxUseDepth) + " deep");
  ctm_ = ctm_ * Affine{1, 0, 0, 1, use_x_, use_y_};
  shared_->use_stack.push_back(target);
  Traversal::load_referenced_element<
      svgpp::referencing_element<svgpp::tag::element::use_>,
      svgpp::expected_elements<svgpp::traits::reusable_elements>,
      svgpp::processed_elements<ReferencedElements>>::load(target, *this);
  shared_->use_stack.pop_back();
}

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

// ---------------------------------------------------------------------------------------
// File and XML.

std::string read_bytes(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "", "is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", std::string("cannot open the file: ") + std::strerror(errno));
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw InputError(path, "", "cannot read the file");
  return s.str();
}

struct XmlErrors {
  std::vector<std::string> messages;
  int first_line = 0;
};

// libxml2 reports through the parser context only: nothing reaches stderr.
void collect_xml_error(void* user, xmlErrorPtr err) {
  auto* ctxt = static_cast<xmlParserCtxtPtr>(user);
  auto* errors = static_cast<XmlErrors*>(ctxt->_private);
  if (!errors || !err || err->level < XML_ERR_ERROR) return;
  if (errors->messages.empty()) errors->first_line = err->line;
  // One line per message: libxml2 puts the offending bytes of an encoding error on a second.
  std::string m = trim(err->message ? err->message : "unknown XML error");
  std::replace(m.begin(), m.end(), '\n', ' ');
  errors->messages.push_back(m);
}

struct DocFree {
  void operator()(xmlDoc* d) const { xmlFreeDoc(d); }
};
struct CtxtFree {
  void operator()(xmlParserCtxt* c) const { xmlFreeParserCtxt(c); }
};

std::unique_ptr<xmlDoc, DocFree> parse_xml(const std::string& path, const std::string& bytes) {
  if (bytes.empty()) throw InputError(path, "", "the file is empty");
  if (bytes.size() > kMaxSvgBytes)
    throw InputError(path, "", "the file is larger than kerf's SVG limit of " +
                                   std::to_string(kMaxSvgBytes >> 20) + " MiB");
  xmlInitParser();
  std::unique_ptr<xmlParserCtxt, CtxtFree> ctxt(xmlNewParserCtxt());
  if (!ctxt) throw InputError(path, "", "cannot start the XML parser");
  XmlErrors errors;
  ctxt->_private = &errors;
  ctxt->sax->serror = collect_xml_error;
  // No network, no DTD loading, no entity substitution: a drawing needs none of them.
  const int opts = XML_PARSE_NONET | XML_PARSE_BIG_LINES | XML_PARSE_NOERROR |
                   XML_PARSE_NOWARNING | XML_PARSE_HUGE;
  std::unique_ptr<xmlDoc, DocFree> doc(xmlCtxtReadMemory(
      ctxt.get(), bytes.data(), static_cast<int>(bytes.size()), path.c_str(), nullptr, opts));
  if (!errors.messages.empty() || !doc || !ctxt->wellFormed) {
    std::string reason = "not well-formed XML: ";
    reason += errors.messages.empty() ? "the parser gave up" : errors.messages.front();
    throw InputError(path, errors.first_line > 0 ? "line " + std::to_string(errors.first_line) : "",
                     reason);
  }
  return doc;
}

// Ids for `use`, and a namespace for hand-written files that forgot xmlns.
void scan(xmlNode* node, xmlNs* adopt, Shared& shared, int depth = 0) {
  for (; node; node = node->next) {
    if (node->type != XML_ELEMENT_NODE) continue;
    if (depth >= kMaxElementDepth)
      throw InputError(shared.file, describe(node),
                       "elements nested deeper than " + std::to_string(kMaxElementDepth));
    if (adopt && !node->ns) xmlSetNs(node, adopt);
    if (auto id = attribute(node, "id")) shared.ids.emplace(*id, node);
    if (in_svg_namespace(node) && local_name(node) == "style")
      shared.skip("<style> sheets not applied (classes that hide elements are ignored)", node);
    scan(node->children, adopt, shared, depth + 1);
  }
}

}  // namespace

Drawing read_svg(const std::string& path, const ReadOptions& options) {
  refuse_larger_than(path, kMaxSvgBytes, "SVG drawings");
  const std::string bytes = read_bytes(path);
  auto doc = parse_xml(path, bytes);
  const SourceText source(bytes);
  doc->_private = const_cast<SourceText*>(&source);
  xmlNode* root = xmlDocGetRootElement(doc.get());
  if (!root) throw InputError(path, "", "the XML has no root element");
  if (local_name(root) != "svg")
    throw InputError(path, describe(root),
                     "not an SVG file: the root element is <" + local_name(root) + ">, not <svg>");

  Shared shared;
  shared.file = path;
  shared.options = &options;
  Drawing drawing;
  drawing.path = path;
  drawing.format = "svg";

  xmlNs* adopt = nullptr;
  if (!root->ns) {
    adopt = xmlNewNs(root, BAD_CAST kSvgNamespace, nullptr);
    drawing.warnings.push_back("no SVG namespace declared (xmlns); read as SVG");
  } else if (!in_svg_namespace(root)) {
    throw InputError(path, describe(root),
                     std::string("not an SVG file: <svg> is in namespace \"") +
                         reinterpret_cast<const char*>(root->ns->href) + "\"");
  }
  scan(root, adopt, shared);

  shared.frame = root_frame(path, root);
  if (shared.frame.viewport_w > 0 && shared.frame.viewport_h > 0)
    shared.lengths.set_viewport_size(shared.frame.viewport_w, shared.frame.viewport_h);
  drawing.units = shared.frame.units;
  drawing.mm_per_unit = shared.frame.sx;
  for (const std::string& w : shared.frame.warnings) drawing.warnings.push_back(w);

  Node context(shared, root);
  try {
    if (!Traversal::load_document(root, context))
      throw InputError(path, describe(root), "svg++ stopped reading the document");
  } catch (const svgpp::exception_base& e) {
    // Our error policy throws InputErrors; anything else svg++ raises lands here.
    throw InputError(path, "", std::string("SVG error: ") + e.what());
  }

  std::vector<std::string> skipped;
  if (shared.empty_subpaths > 0)
    skipped.push_back("skipped " + std::to_string(shared.empty_subpaths) + " empty subpath" +
                      (shared.empty_subpaths == 1 ? "" : "s") + " (a moveto with nothing drawn)");
  for (const auto& [kind, tally] : shared.skipped)
    skipped.push_back(kind + ": " + std::to_string(tally.count) + " (first: " + tally.first + ")");
  drawing.warnings.insert(drawing.warnings.end(), skipped.begin(), skipped.end());

  if (shared.pieces.empty()) {
    std::string reason = "the drawing has no closed outline to cut";
    for (size_t i = 0; i < skipped.size(); ++i) reason += (i == 0 ? " (" : "; ") + skipped[i];
    if (!skipped.empty()) reason += ")";
    throw InputError(path, describe(root), reason);
  }
  drawing.outline = finish_outline(path, std::move(shared.pieces), options, drawing.warnings);
  return drawing;
}

}  // namespace kerf::formats
