// S.plan.json into plain value types (exporters/plan_json_read.hpp).
#include "exporters/plan_json_read.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "formats/input_error.hpp"

namespace kerf::exporters {
namespace {

using json = nlohmann::json;

// Field access that names the file and the entity in every error.
class Fields {
 public:
  explicit Fields(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& where, const std::string& why) const {
    throw formats::InputError(file_, where, why);
  }
  const json& member(const json& obj, const char* key, const std::string& where) const {
    if (!obj.is_object()) fail(where, "expected an object");
    const auto it = obj.find(key);
    if (it == obj.end()) fail(where, std::string("'") + key + "' is missing");
    return *it;
  }
  const json* optional(const json& obj, const char* key) const {
    if (!obj.is_object()) return nullptr;
    const auto it = obj.find(key);
    return it == obj.end() || it->is_null() ? nullptr : &*it;
  }
  double number(const json& obj, const char* key, const std::string& where) const {
    const json& v = member(obj, key, where);
    if (!v.is_number() || !std::isfinite(v.get<double>())) fail(where, std::string("'") + key + "' must be a finite number");
    return v.get<double>();
  }
  double number_or(const json& obj, const char* key, double fallback, const std::string& where) const {
    return optional(obj, key) ? number(obj, key, where) : fallback;
  }
  int integer(const json& obj, const char* key, const std::string& where) const {
    const json& v = member(obj, key, where);
    if (!v.is_number_integer()) fail(where, std::string("'") + key + "' must be an integer");
    return v.get<int>();
  }
  int integer_or(const json& obj, const char* key, int fallback, const std::string& where) const {
    return optional(obj, key) ? integer(obj, key, where) : fallback;
  }
  std::string text_or(const json& obj, const char* key, const std::string& where) const {
    const json* v = optional(obj, key);
    if (!v) return {};
    if (!v->is_string()) fail(where, std::string("'") + key + "' must be a string");
    return v->get<std::string>();
  }
  const json& array(const json& obj, const char* key, const std::string& where) const {
    const json& v = member(obj, key, where);
    if (!v.is_array()) fail(where, std::string("'") + key + "' must be an array");
    return v;
  }
  // An optional member that must be an array when present.
  const json* optional_array(const json& obj, const char* key, const std::string& where) const {
    const json* v = optional(obj, key);
    if (v && !v->is_array()) fail(where, std::string("'") + key + "' must be an array");
    return v;
  }
  PlanXy point(const json& v, const std::string& where) const {
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
      fail(where, "a point must be [x, y]");
    const PlanXy p{v[0].get<double>(), v[1].get<double>()};
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) fail(where, "a point must be finite");
    return p;
  }
  PlanXyLine polyline(const json& v, const std::string& where) const {
    if (!v.is_array()) fail(where, "a polyline must be an array of [x, y]");
    PlanXyLine out;
    out.reserve(v.size());
    for (const json& p : v) out.push_back(point(p, where));
    return out;
  }

 private:
  std::string file_;
};

std::string at(const char* list, size_t i) { return std::string(list) + "[" + std::to_string(i) + "]"; }

void read_summary(const Fields& f, const json& j, PlanFile& p) {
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
    if (f.optional(*len, "total")) p.total = f.number(*len, "total", "lengths");
  }
  p.duration = f.number_or(j, "duration", 0.0, "duration");
  if (const json* w = f.optional(j, "warnings"); w && w->is_array())
    for (const json& x : *w)
      if (x.is_string()) p.warnings.push_back(x.get<std::string>());
}

void read_loops(const Fields& f, const json& j, PlanFile& p) {
  const json& loops = f.array(j, "loops", "");
  for (size_t i = 0; i < loops.size(); ++i) {
    PlanFileLoop l;
    l.part = f.integer(loops[i], "part", at("loops", i));
    const json& hole = f.member(loops[i], "hole", at("loops", i));
    if (!hole.is_boolean()) f.fail(at("loops", i), "'hole' must be true or false");
    l.hole = hole.get<bool>();
    p.loops.push_back(std::move(l));
  }
  if (const json* parts = f.optional_array(j, "parts", ""))
    for (size_t i = 0; i < parts->size(); ++i) {
      PlanFilePart part;
      part.outer = f.integer((*parts)[i], "outer", at("parts", i));
      for (const json& h : f.array((*parts)[i], "holes", at("parts", i)))
        if (h.is_number_integer()) part.holes.push_back(h.get<int>());
      p.parts.push_back(std::move(part));
    }
  const json* g = f.optional(j, "geometry");
  if (!g) return;
  const json& gl = f.array(*g, "loops", "geometry");
  if (gl.size() != p.loops.size()) f.fail("geometry.loops", "must have one polyline per loop");
  for (size_t i = 0; i < gl.size(); ++i) p.loops[i].points = f.polyline(gl[i], at("geometry.loops", i));
  if (const json* gc = f.optional_array(*g, "closure", "geometry"))
    for (size_t i = 0; i < gc->size(); ++i) p.closure.push_back(f.polyline((*gc)[i], at("geometry.closure", i)));
  p.has_geometry = true;
}

char section_type(const Fields& f, const std::string& word, const std::string& where) {
  if (word.size() != 1 || std::string("OCIS").find(word[0]) == std::string::npos)
    f.fail(where, "unknown type '" + word + "' (a section is one of O C I S)");
  return word[0];
}

void read_sections(const Fields& f, const json& j, PlanFile& p) {
  const json& secs = f.array(j, "sections", "");
  for (size_t i = 0; i < secs.size(); ++i) {
    const json& o = secs[i];
    const std::string w = at("sections", i);
    PlanFileSection s;
    s.id = f.integer(o, "id", w);
    s.loop = f.integer(o, "loop", w);
    s.type = section_type(f, f.text_or(o, "type", w), w);
    s.s0 = f.number(o, "s0", w);
    s.s1 = f.number(o, "s1", w);
    s.length = f.number(o, "length", w);
    s.order = f.integer_or(o, "order", -1, w);
    s.direction = f.integer_or(o, "direction", 0, w);
    if (s.loop < 0 || (p.has_geometry && static_cast<size_t>(s.loop) >= p.loops.size()))
      f.fail(w, "'loop' names no loop");
    p.sections.push_back(s);
  }
}

// Calls entry(o, where) for each element of the optional array j[key].
template <class Entry>
void each_entry(const Fields& f, const json& j, const char* key, Entry&& entry) {
  const json* items = f.optional_array(j, key, "");
  if (!items) return;
  for (size_t i = 0; i < items->size(); ++i) entry((*items)[i], at(key, i));
}

PlanFileLink link_of(const Fields& f, const json& o, const std::string& w) {
  PlanFileLink l;
  l.id = f.integer(o, "id", w);
  l.kind = f.text_or(o, "kind", w);
  l.from_section = f.integer_or(o, "from_section", -1, w);
  l.to_section = f.integer_or(o, "to_section", -1, w);
  l.length = f.number_or(o, "length", 0.0, w);
  return l;
}

PlanFileUnreachable unreachable_of(const Fields& f, const json& o, const std::string& w) {
  PlanFileUnreachable u;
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
  return u;
}

PlanFilePilotHole pilot_hole_of(const Fields& f, const json& o, const std::string& w) {
  PlanFilePilotHole h;
  h.loop = f.integer(o, "loop", w);
  h.at = f.point(f.member(o, "at", w), w);
  if (const json* b = f.optional(o, "blade")) h.blade = f.point(*b, w);
  const json* used = f.optional(o, "used");
  h.used = used && used->is_boolean() && used->get<bool>();
  return h;
}

void read_links(const Fields& f, const json& j, PlanFile& p) {
  each_entry(f, j, "links", [&](const json& o, const std::string& w) { p.links.push_back(link_of(f, o, w)); });
}

void read_unreachable(const Fields& f, const json& j, PlanFile& p) {
  each_entry(f, j, "unreachable",
             [&](const json& o, const std::string& w) { p.unreachable.push_back(unreachable_of(f, o, w)); });
}

void read_pilot_holes(const Fields& f, const json& j, PlanFile& p) {
  each_entry(f, j, "pilot_holes",
             [&](const json& o, const std::string& w) { p.pilot_holes.push_back(pilot_hole_of(f, o, w)); });
}

}  // namespace

namespace {
PlanFile plan_file_of(const json& j, const std::string& where);
}  // namespace

PlanFile parse_plan_file(const std::string& json_text, const std::string& where) {
  json j;
  try {
    j = json::parse(json_text);
  } catch (const json::parse_error& e) {
    throw formats::InputError(where, "byte " + std::to_string(e.byte), "not JSON: " + std::string(e.what()));
  } catch (const json::exception& e) {  // a number beyond double range (out_of_range.406)
    throw formats::InputError(where, "", "not JSON kerf can read: " + std::string(e.what()));
  }
  try {
    return plan_file_of(j, where);
  } catch (const json::exception& e) {  // a field of an unexpected type that a check missed
    throw formats::InputError(where, "", "not a kerf plan summary: " + std::string(e.what()));
  }
}

namespace {
PlanFile plan_file_of(const json& j, const std::string& where) {
  const Fields f(where);
  if (!j.is_object() || j.value("format", std::string()) != "kerf-plan")
    f.fail("", "not a kerf plan summary (\"format\": \"kerf-plan\" is missing)");
  if (!j.contains("version") || !j["version"].is_number_integer() || j["version"].get<int>() != 1)
    f.fail("version", "only version 1 plan summaries are supported");
  PlanFile p;
  read_summary(f, j, p);
  read_loops(f, j, p);
  read_sections(f, j, p);
  read_links(f, j, p);
  read_unreachable(f, j, p);
  read_pilot_holes(f, j, p);
  return p;
}
}  // namespace

PlanFile read_plan_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw formats::InputError(path, "", "cannot open the plan summary");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_plan_file(text.str(), path);
}

std::string plan_file_beside(const std::string& plan_json_path, const std::string& ending) {
  const std::string suffix = ".plan.json";
  if (plan_json_path.size() > suffix.size() &&
      plan_json_path.compare(plan_json_path.size() - suffix.size(), suffix.size(), suffix) == 0)
    return plan_json_path.substr(0, plan_json_path.size() - suffix.size()) + ending;
  return std::filesystem::path(plan_json_path).replace_extension(ending).string();
}

}  // namespace kerf::exporters
