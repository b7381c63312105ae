// S.plan.json (plan_json.hpp). The text is nlohmann-json's dump(2) of the plan's object, byte
// for byte, but written a member at a time: the geometry (10^5 points at 10^5 vertices, each
// a two-element array) goes straight into the text instead of into a tree of its own first
// (a 6.7 MB file was a tree of ~10^6 json nodes built, dumped and freed). Small members are
// still nlohmann values, dumped and indented to their depth; numbers are nlohmann's.
// PlanJson.StreamedTextIsTheTreeDumped (tests/report/plan_json_test.cpp) pins the identity.
#include "exporters/plan_json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "geometry/ring.hpp"

namespace kerf::exporters {
namespace {

using nlohmann::json;

constexpr int kIndentStep = 2;  // dump(2)
// Room reserved for the text, so that it is not copied as it grows: a geometry point is about
// 60 bytes ("[", two numbers of ~18 characters, indents of 8 and 10), the rest a few kB a
// section. Too little only costs copies.
constexpr size_t kBytesPerPoint = 64;
constexpr size_t kBytesBesidesPoints = 1 << 16;

// Writes an object's or array's members in order, as dump(2) lays them out: one per line at
// the depth's indent, separated by ",\n", the closing bracket back at the outer indent.
class Writer {
 public:
  explicit Writer(std::string& out) : out_(out) {}

  void open(char bracket) {
    out_ += bracket;
    ++depth_;
    first_.push_back(true);
  }
  // Closes what open() began; an object or array without members is "{}" or "[]".
  void close(char bracket) {
    const bool empty = first_.back();
    first_.pop_back();
    --depth_;
    if (!empty) {
      out_ += '\n';
      indent();
    }
    out_ += bracket;
  }
  // Starts the next member of an object ("key": ) or array.
  void key(const char* name) {
    next();
    out_ += '"';
    out_ += name;  // kerf's own keys: nothing to escape
    out_ += "\": ";
  }
  void element() { next(); }
  // A small value, dumped by nlohmann and indented to this depth.
  void value(const json& v) {
    const std::string text = v.dump(kIndentStep);
    // Strings in the text hold no raw newline (dump escapes it): every '\n' is layout.
    for (char ch : text) {
      out_ += ch;
      if (ch == '\n') indent();
    }
  }
  // As dump() writes a double: nlohmann's shortest round-trip digits, null when not finite
  // (json(v).dump() would build a serializer, and look up the locale, per number).
  void number(double v) {
    if (!std::isfinite(v)) {
      out_ += "null";
      return;
    }
    char buf[64];
    const char* end = nlohmann::detail::to_chars(buf, buf + sizeof buf, v);
    out_.append(buf, static_cast<size_t>(end - buf));
  }
  // A point as dump(2) writes a two-element array.
  void point(const geometry::Point& p) {
    open('[');
    element();
    number(p.x);
    element();
    number(p.y);
    close(']');
  }
  void points(const geometry::Polyline& pts) {
    open('[');
    for (const geometry::Point& p : pts) {
      element();
      point(p);
    }
    close(']');
  }

 private:
  void next() {
    if (!first_.back()) out_ += ',';
    first_.back() = false;
    out_ += '\n';
    indent();
  }
  void indent() { out_.append(static_cast<size_t>(kIndentStep * depth_), ' '); }

  std::string& out_;
  int depth_ = 0;
  std::vector<bool> first_;
};

json parameters(const planner::Plan& plan, const PlanSource& src) {
  const auto& cfg = plan.config;
  return {{"rmin", cfg.rmin},
          {"feed", src.feed},
          {"kerf", cfg.kerf},
          {"kerf_offset", 0.5 * cfg.kerf},
          {"tool", src.tool},
          {"chord_tol", src.chord_tol},
          {"pilot_holes", cfg.pilot_holes == planner::PilotHoles::Auto ? "auto" : "report"},
          {"pilot_hole_radius", cfg.pilot_hole_radius},
          {"coverage_tol", cfg.coverage_tol},
          {"tooth_pitch", cfg.tooth_pitch}};
}

void loops(Writer& w, const planner::Plan& plan) {
  w.open('[');
  for (size_t i = 0; i < plan.target.loops.size(); ++i) {
    const auto& l = plan.target.loops[i];
    w.element();
    w.value({{"id", i},
             {"part", l.part},
             {"hole", l.is_hole()},
             {"length", geometry::perimeter(l.points)},
             {"area", std::abs(geometry::signed_area(l.points))}});
  }
  w.close(']');
}

void parts(Writer& w, const planner::Plan& plan) {
  w.open('[');
  for (size_t i = 0; i < plan.target.parts.size(); ++i) {
    w.element();
    w.value({{"id", i}, {"outer", plan.target.parts[i].outer}, {"holes", plan.target.parts[i].holes}});
  }
  w.close(']');
}

void sections(Writer& w, const planner::Plan& plan) {
  w.open('[');
  for (const auto& s : plan.sections) {
    w.element();
    w.value({{"id", s.id},
             {"loop", s.loop},
             {"type", std::string(1, planner::to_char(s.type))},
             {"s0", s.s0},
             {"s1", s.s1},
             {"length", s.length},
             {"order", s.order},
             {"direction", s.direction}});
  }
  w.close(']');
}

void links(Writer& w, const planner::Plan& plan) {
  w.open('[');
  for (const auto& l : plan.links) {
    w.element();
    w.value({{"id", l.id}, {"kind", planner::to_string(l.kind)}, {"from_section", l.from_section},
             {"to_section", l.to_section}, {"length", l.length}});
  }
  w.close(']');
}

json remedy(const planner::Unreachable& u) {
  json r = json::object();
  if (u.pilot_hole) r["pilot_hole"] = {u.pilot_hole->x, u.pilot_hole->y};
  if (!u.relief_cut.empty()) {
    json rc = json::array();
    for (const auto& p : u.relief_cut) rc.push_back({p.x, p.y});
    r["relief_cut"] = rc;
  }
  return r;
}

// Each stretch's members in the object's (sorted) key order; its points streamed.
void unreachable(Writer& w, const planner::Plan& plan) {
  w.open('[');
  for (const auto& u : plan.unreachable) {
    w.element();
    w.open('{');
    w.key("length");
    w.value(u.length);
    w.key("loop");
    w.value(u.loop);
    w.key("points");
    w.points(u.points);
    w.key("reason");
    w.value(u.reason);
    w.key("remedy");
    w.value(remedy(u));
    w.key("s0");
    w.value(u.s0);
    w.key("s1");
    w.value(u.s1);
    w.close('}');
  }
  w.close(']');
}

void pilot_holes(Writer& w, const planner::Plan& plan) {
  w.open('[');
  for (const auto& p : plan.pilot_holes) {
    w.element();
    w.value({{"loop", p.loop}, {"at", {p.at.x, p.at.y}}, {"used", p.used}, {"blade", {p.blade.x, p.blade.y}}});
  }
  w.close(']');
}

// The followed curve (after the kerf offset) and the closure's boundary, as closed polylines
// in mm, so reports can be drawn again without planning.
void geometry_of(Writer& w, const planner::Plan& plan) {
  w.open('{');
  w.key("closure");
  w.open('[');
  for (const auto& c : plan.closure) {
    w.element();
    w.points(c);
  }
  w.close(']');
  w.key("loops");
  w.open('[');
  for (const auto& l : plan.target.loops) {
    w.element();
    w.points(l.points);
  }
  w.close(']');
  w.close('}');
}

}  // namespace

std::string plan_json(const planner::Plan& plan, const PlanSource& src) {
  std::string out;
  size_t points = 0;
  for (const auto& c : plan.closure) points += c.size();
  for (const auto& l : plan.target.loops) points += l.points.size();
  out.reserve(kBytesPerPoint * points + kBytesBesidesPoints);
  Writer w(out);
  // The members in the order nlohmann's (sorted) object dumps them.
  w.open('{');
  w.key("complete");
  w.value(plan.unreachable.empty());
  w.key("duration");
  w.value(src.duration);
  w.key("format");
  w.value("kerf-plan");
  w.key("geometry");
  geometry_of(w, plan);
  w.key("kerf_version");
  w.value(KERF_VERSION);
  w.key("lengths");
  w.value({{"cutting", plan.cutting_length()},
           {"reversing", plan.reversing_length()},
           {"link", plan.link_length()},
           {"total", plan.total_length()}});
  w.key("links");
  links(w, plan);
  w.key("loops");
  loops(w, plan);
  w.key("parameters");
  w.value(parameters(plan, src));
  w.key("parts");
  parts(w, plan);
  w.key("pilot_holes");
  pilot_holes(w, plan);
  w.key("sections");
  sections(w, plan);
  w.key("source");
  w.value({{"file", src.file}, {"sha256", src.sha256}, {"units", src.units}});
  w.key("unreachable");
  unreachable(w, plan);
  w.key("version");
  w.value(1);
  w.key("warnings");
  w.value(plan.warnings);
  w.close('}');
  out += '\n';
  return out;
}

}  // namespace kerf::exporters
