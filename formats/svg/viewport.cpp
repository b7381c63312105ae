#include "formats/svg/viewport.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>
#include <sstream>

#include "formats/drawing.hpp"
#include "formats/svg/element.hpp"
#include "formats/svg/text.hpp"

namespace kerf::formats::svg {
namespace {

// Scales of width/viewBox and height/viewBox this close are one scale, not two aspects
// (tests/formats/svg_reader_test.cpp: SvgText.ScaleFromViewBox against
// SvgText.AspectDisagreementFollowsPreserveAspectRatio).
constexpr double kSameScale = 1e-6;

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

std::string unit_name(double s) {
  const std::pair<const char*, double> named[] = {{"mm", 1.0},          {"cm", 10.0},
                                                  {"in", 25.4},         {"pt", 25.4 / 72.0},
                                                  {"pc", 25.4 / 6.0},   {"px", kMmPerPx},
                                                  {"m", 1000.0}};
  for (auto [name, mm] : named)
    if (std::abs(s - mm) <= 1e-9 * mm) return name;
  return fmt(s) + " mm";
}

// What decided the scale, for Drawing::units: "width=100mm, viewBox 0 0 100 100".
struct Evidence {
  std::string text;
  void add(const std::string& s) { text += (text.empty() ? "" : ", ") + s; }
};

struct ViewBox {
  std::array<double, 4> v{};
  std::string text;  // as written, trimmed
};

// width or height in mm; nullopt when absent or relative (%, em, ex: with a warning).
std::optional<Length> absolute_size(const std::string& file, const std::string& where,
                                    xmlNode* root, const char* name, Frame& f) {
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
}

std::optional<ViewBox> read_viewbox(const std::string& file, const std::string& where,
                                    xmlNode* root) {
  auto raw = attribute(root, "viewBox");
  if (!raw) return std::nullopt;
  ViewBox vb;
  vb.text = trim(*raw);
  const auto v = parse_viewbox(*raw);
  if (!v) throw InputError(file, where, "invalid viewBox \"" + clip(vb.text) + "\"");
  if (!((*v)[2] > 0 && (*v)[3] > 0))
    throw InputError(file, where, "viewBox width and height must be positive: \"" + vb.text + "\"");
  vb.v = *v;
  return vb;
}

// Two scales that disagree: preserveAspectRatio decides, with a warning.
void fit_aspect(Frame& f, double sx, double sy, xmlNode* root, Evidence& evidence) {
  const Fit fit = parse_fit(attribute(root, "preserveAspectRatio").value_or(""));
  if (fit == Fit::None) {
    f.sx = sx;
    f.sy = sy;
    f.warnings.push_back("width/height and viewBox differ in aspect and preserveAspectRatio "
                         "is none: x is scaled by " + fmt(sx) + " and y by " + fmt(sy) +
                         " mm per user unit");
    evidence.add("preserveAspectRatio none");
  } else {
    f.sx = f.sy = fit == Fit::Meet ? std::min(sx, sy) : std::max(sx, sy);
    f.warnings.push_back("width/height and viewBox differ in aspect (" + fmt(sx) + " vs " +
                         fmt(sy) + " mm per user unit); preserveAspectRatio " +
                         (fit == Fit::Meet ? "meet takes the smaller" : "slice takes the larger"));
    evidence.add(fit == Fit::Meet ? "preserveAspectRatio meet" : "preserveAspectRatio slice");
  }
}

// A viewBox and an absolute width and/or height: s = width / viewBox width, or height / viewBox
// height.
void scale_to_viewbox(Frame& f, const ViewBox& vb, const std::optional<Length>& width,
                      const std::optional<Length>& height, xmlNode* root, Evidence& evidence) {
  evidence.add("viewBox " + vb.text);
  const double sx = width ? width->value / vb.v[2] : 0;
  const double sy = height ? height->value / vb.v[3] : 0;
  if (!width || !height || std::abs(sx - sy) <= kSameScale * std::max(sx, sy))
    f.sx = f.sy = width ? sx : sy;
  else
    fit_aspect(f, sx, sy, root, evidence);
  f.viewport_w = vb.v[2];
  f.viewport_h = vb.v[3];
  f.units = unit_name(f.sx) + " (" + evidence.text + ")";
}

// No viewBox, or no absolute size: one user unit is one px.
void scale_to_px(Frame& f, const std::optional<ViewBox>& vb, const std::optional<Length>& width,
                 const std::optional<Length>& height, Evidence& evidence) {
  if (vb) {
    evidence.add("viewBox " + vb->text + " without width/height");
    f.viewport_w = vb->v[2];
    f.viewport_h = vb->v[3];
  } else if (width || height) {
    evidence.add("no viewBox");
    f.viewport_w = width ? width->value / kMmPerPx : 0;
    f.viewport_h = height ? height->value / kMmPerPx : 0;
  } else {
    evidence.add("no width/height");
  }
  f.units = "px (" + evidence.text + ": 1 user unit = 1 px = 25.4/96 mm)";
}

}  // namespace

Frame root_frame(const std::string& file, xmlNode* root) {
  const std::string where = describe(root);
  Frame f;
  const auto width = absolute_size(file, where, root, "width", f);
  const auto height = absolute_size(file, where, root, "height", f);
  const auto vb = read_viewbox(file, where, root);

  Evidence evidence;
  if (width) evidence.add("width=" + width->text);
  if (height) evidence.add("height=" + height->text);
  if (vb && (width || height)) scale_to_viewbox(f, *vb, width, height, root, evidence);
  else scale_to_px(f, vb, width, height, evidence);
  return f;
}

}  // namespace kerf::formats::svg
