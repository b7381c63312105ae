// plan.json (docs/formats.md) into the viewer's value types.
#include "view/view_plan.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "formats/input_error.hpp"

namespace kerf::view {
namespace {

using json = nlohmann::json;

// Field access that names the file and the entity in every error.
class Fields {
 public:
  explicit Fields(std::string file) : file_(std::move(file)) {}
  [[noreturn]] void fail(const std::string& where, const std::string& reason) const {
    throw formats::InputError(file_, where, reason);
  }
  const json& member(const json& o, const char* key, const std::string& where) const {
    if (!o.is_object() || !o.contains(key)) fail(where, std::string("'") + key + "' is missing");
    return o[key];
  }
  const json* optional(const json& o, const char* key) const {
    return o.is_object() && o.contains(key) && !o[key].is_null() ? &o[key] : nullptr;
  }
  double number(const json& o, const char* key, const std::string& where) const {
    const json& v = member(o, key, where);
    if (!v.is_number() || !std::isfinite(v.get<double>())) fail(where, std::string("'") + key + "' must be a finite number");
    return v.get<double>();
  }
  double number_or(const json& o, const char* key, double fallback, const std::string& where) const {
    return optional(o, key) ? number(o, key, where) : fallback;
  }
  int integer(const json& o, const char* key, const std::string& where) const {
    const json& v = member(o, key, where);
    if (!v.is_number_integer()) fail(where, std::string("'") + key + "' must be an integer");
    return v.get<int>();
  }
  int integer_or(const json& o, const char* key, int fallback, const std::string& where) const {
    return optional(o, key) ? integer(o, key, where) : fallback;
  }
  std::string text_or(const json& o, const char* key, const std::string& where) const {
    const json* v = optional(o, key);
    if (!v) return "";
    if (!v->is_string()) fail(where, std::string("'") + key + "' must be a string");
    return v->get<std::string>();
  }
  const json& array(const json& o, const char* key, const std::string& where) const {
    const json& v = member(o, key, where);
    if (!v.is_array()) fail(where, std::string("'") + key + "' must be an array");
    return v;
  }
  Xy point(const json& v, const std::string& where) const {
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
      fail(where, "a point must be [x, y]");
    return {v[0].get<double>(), v[1].get<double>()};
  }
  Polyline polyline(const json& v, const std::string& where) const {
    if (!v.is_array()) fail(where, "a polyline must be an array of [x, y]");
    Polyline out;
    out.reserve(v.size());
    for (const json& p : v) out.push_back(point(p, where));
    return out;
  }

 private:
  std::string file_;
};

std::string at(const char* list, size_t i) { return std::string(list) + "[" + std::to_string(i) + "]"; }

PathKind section_type(const Fields& f, const std::string& word, const std::string& where) {
  if (word.size() == 1)
    switch (word[0]) {
      case 'O': return PathKind::Outside;
      case 'C': return PathKind::Convex;
      case 'I': return PathKind::Interior;
      case 'S': return PathKind::SawTooth;
      default: break;
    }
  f.fail(where, "'type' must be one of O C I S, not '" + word + "'");
}

void read_summary(const Fields& f, const json& j, ViewPlan& p) {
  if (const json* src = f.optional(j, "source")) {
    p.source_file = f.text_or(*src, "file", "source");
    p.units = f.text_or(*src, "units", "source");
  }
  p.kerf_version = f.text_or(j, "kerf_version", "kerf_version");
  const json& par = f.member(j, "parameters", "");
  p.rmin = f.number(par, "rmin", "parameters");
  p.feed = f.number_or(par, "feed", 0.0, "parameters");
  p.kerf = f.number_or(par, "kerf", 0.0, "parameters");
  p.tool = f.text_or(par, "tool", "parameters");
  if (const json* len = f.optional(j, "lengths")) {
    p.cutting = f.number_or(*len, "cutting", 0.0, "lengths");
    p.reversing = f.number_or(*len, "reversing", 0.0, "lengths");
    p.link = f.number_or(*len, "link", 0.0, "lengths");
    p.total = f.number_or(*len, "total", p.cutting + p.reversing + p.link, "lengths");
  }
  p.duration = f.number_or(j, "duration", 0.0, "duration");
  if (const json* w = f.optional(j, "warnings"); w && w->is_array())
    for (const json& x : *w)
      if (x.is_string()) p.warnings.push_back(x.get<std::string>());
}

void read_loops(const Fields& f, const json& j, ViewPlan& p) {
  const json& loops = f.array(j, "loops", "");
  for (size_t i = 0; i < loops.size(); ++i) {
    ViewLoop l;
    l.part = f.integer(loops[i], "part", at("loops", i));
    const json& hole = f.member(loops[i], "hole", at("loops", i));
    if (!hole.is_boolean()) f.fail(at("loops", i), "'hole' must be true or false");
    l.hole = hole.get<bool>();
    p.loops.push_back(std::move(l));
  }
  const json* g = f.optional(j, "geometry");
  if (!g) {
    p.warnings.push_back("plan.json has no loop geometry: the target curve is not drawn");
    p.loops.clear();
    return;
  }
  const json& gl = f.array(*g, "loops", "geometry");
  if (gl.size() != p.loops.size()) f.fail("geometry.loops", "must have one polyline per loop");
  for (size_t i = 0; i < gl.size(); ++i) p.loops[i].points = f.polyline(gl[i], at("geometry.loops", i));
  if (const json* gc = f.optional(*g, "closure"))
    for (size_t i = 0; i < gc->size(); ++i) p.closure.push_back(f.polyline((*gc)[i], at("geometry.closure", i)));
}

void read_sections(const Fields& f, const json& j, ViewPlan& p) {
  const json& secs = f.array(j, "sections", "");
  for (size_t i = 0; i < secs.size(); ++i) {
    const json& o = secs[i];
    const std::string w = at("sections", i);
    ViewSection s;
    s.id = f.integer(o, "id", w);
    s.loop = f.integer(o, "loop", w);
    s.type = section_type(f, f.text_or(o, "type", w), w);
    s.s0 = f.number(o, "s0", w);
    s.s1 = f.number(o, "s1", w);
    s.length = f.number(o, "length", w);
    s.order = f.integer_or(o, "order", -1, w);
    s.direction = f.integer_or(o, "direction", 0, w);
    if (s.loop < 0 || (!p.loops.empty() && static_cast<size_t>(s.loop) >= p.loops.size()))
      f.fail(w, "'loop' names no loop");
    if (!p.loops.empty()) s.points = loop_stretch(p.loops[static_cast<size_t>(s.loop)].points, s.s0, s.s1, s.length);
    p.sections.push_back(std::move(s));
  }
}

void read_links(const Fields& f, const json& j, ViewPlan& p) {
  const json* links = f.optional(j, "links");
  if (!links) return;
  for (size_t i = 0; i < links->size(); ++i) {
    const json& o = (*links)[i];
    const std::string w = at("links", i);
    ViewLink l;
    l.id = f.integer(o, "id", w);
    l.kind = f.text_or(o, "kind", w);
    l.from_section = f.integer_or(o, "from_section", -1, w);
    l.to_section = f.integer_or(o, "to_section", -1, w);
    l.length = f.number_or(o, "length", 0.0, w);
    p.links.push_back(std::move(l));
  }
}

void read_unreachable(const Fields& f, const json& j, ViewPlan& p) {
  if (const json* un = f.optional(j, "unreachable"))
    for (size_t i = 0; i < un->size(); ++i) {
      const json& o = (*un)[i];
      const std::string w = at("unreachable", i);
      ViewUnreachable u;
      u.loop = f.integer(o, "loop", w);
      u.s0 = f.number_or(o, "s0", 0.0, w);
      u.s1 = f.number_or(o, "s1", 0.0, w);
      u.length = f.number_or(o, "length", 0.0, w);
      u.points = f.polyline(f.member(o, "points", w), w + ".points");
      u.reason = f.text_or(o, "reason", w);
      if (const json* rem = f.optional(o, "remedy")) {
        if (const json* ph = f.optional(*rem, "pilot_hole")) u.pilot_hole = f.point(*ph, w + ".remedy");
        if (const json* rc = f.optional(*rem, "relief_cut")) u.relief_cut = f.polyline(*rc, w + ".remedy");
      }
      p.unreachable.push_back(std::move(u));
    }
  if (const json* ph = f.optional(j, "pilot_holes"))
    for (size_t i = 0; i < ph->size(); ++i) {
      const json& o = (*ph)[i];
      const std::string w = at("pilot_holes", i);
      ViewPilotHole h;
      h.loop = f.integer(o, "loop", w);
      h.at = f.point(f.member(o, "at", w), w);
      if (const json* b = f.optional(o, "blade")) h.blade = f.point(*b, w);
      p.pilot_holes.push_back(h);
    }
  p.complete = p.unreachable.empty();
}

double distance(Xy a, Xy b) { return std::hypot(a.x - b.x, a.y - b.y); }

Xy lerp(Xy a, Xy b, double u) { return {a.x + u * (b.x - a.x), a.y + u * (b.y - a.y)}; }

}  // namespace

ViewPlan parse_view_plan(const std::string& json_text, const std::string& where) {
  json j;
  try {
    j = json::parse(json_text);
  } catch (const json::parse_error& e) {
    throw formats::InputError(where, "byte " + std::to_string(e.byte), "not JSON: " + std::string(e.what()));
  }
  const Fields f(where);
  if (!j.is_object() || j.value("format", std::string()) != "kerf-plan")
    f.fail("", "not a kerf plan summary (\"format\": \"kerf-plan\" is missing)");
  if (!j.contains("version") || !j["version"].is_number_integer() || j["version"].get<int>() != 1)
    f.fail("version", "only version 1 plan summaries are supported");
  ViewPlan p;
  read_summary(f, j, p);
  read_loops(f, j, p);
  read_sections(f, j, p);
  read_links(f, j, p);
  read_unreachable(f, j, p);
  return p;
}

ViewPlan read_view_plan(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw formats::InputError(path, "", "cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_view_plan(text.str(), path);
}

Polyline loop_stretch(const Polyline& loop, double s0, double s1, double length) {
  Polyline out;
  const size_t n = loop.size();
  if (n < 2) return loop;
  double perimeter = 0.0;
  for (size_t i = 0; i < n; ++i) perimeter += distance(loop[i], loop[(i + 1) % n]);
  if (perimeter <= 0.0) return {loop.front()};
  const double from = std::fmod(std::fmod(s0, perimeter) + perimeter, perimeter);
  double span = s1 - s0;
  if (span < 0.0 || (span == 0.0 && length > 0.0)) span += perimeter;
  span = std::min(span, perimeter);
  const double to = from + span;
  // Walk the loop twice round at most, keeping the vertices strictly inside [from, to].
  double s = 0.0;
  for (size_t k = 0; k < 2 * n && s < to; ++k) {
    const Xy a = loop[k % n], b = loop[(k + 1) % n];
    const double d = distance(a, b);
    if (d > 0.0 && s + d >= from) {
      if (out.empty()) out.push_back(lerp(a, b, (from - s) / d));
      if (s + d < to) out.push_back(b);
      else out.push_back(lerp(a, b, (to - s) / d));
    }
    s += d;
  }
  return out;
}

}  // namespace kerf::view
