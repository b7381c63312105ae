// The page's data block (docs/report.md, "Viewer"): columns of numbers, rounded for size.
#include <cmath>

#include <nlohmann/json.hpp>

#include "exporters/palette.hpp"
#include "view/view.hpp"

namespace kerf::view {
namespace {

using json = nlohmann::json;
namespace pal = exporters::palette;

// Printed precision, as steps per unit: 1 um and 1 ms are far below what the page can show,
// and every digit dropped is a byte per number saved.
constexpr double kPerMillimetre = 1e3;
constexpr double kPerSecond = 1e3;
constexpr double kPerRadian = 1e4;
constexpr double kPerSpeed = 1e2;  // per mm/s

// Dividing by a whole number gives the double nearest the decimal, which prints shortest.
double rounded(double v, double per_unit) { return std::round(v * per_unit) / per_unit; }
double mm(double v) { return rounded(v, kPerMillimetre); }

json flat(const Polyline& p) {
  json a = json::array();
  for (const Xy& q : p) a.push_back(mm(q.x)), a.push_back(mm(q.y));
  return a;
}

json point(Xy p) { return json::array({mm(p.x), mm(p.y)}); }

json palette_json() {
  return {{"O", pal::css_hex(pal::kOutside)},   {"C", pal::css_hex(pal::kConvex)},
          {"I", pal::css_hex(pal::kInterior)},  {"S", pal::css_hex(pal::kSawTooth)},
          {"L", pal::css_hex(pal::kLink)},      {"Ledge", pal::css_hex(pal::kLinkEdge)},
          {"R", pal::css_hex(pal::kReverse)},   {"U", pal::css_hex(pal::kUnreachable)},
          {"Utext", pal::css_hex(pal::kUnreachableText)},
          {"X", pal::css_hex(pal::kRelief)},    {"P", pal::css_hex(pal::kPilot)},
          {"K", pal::css_hex(pal::kClosure)},   {"T", pal::css_hex(pal::kTarget)}};
}

json summary_json(const ViewInput& in) {
  const exporters::PlanFile& f = in.plan.file;
  return {{"source", f.source_file}, {"units", f.units}, {"tool", f.tool}, {"kerf_version", f.kerf_version},
          {"rmin", f.rmin}, {"feed", f.feed}, {"kerf", f.kerf}, {"cutting", mm(f.cutting)},
          {"reversing", mm(f.reversing)}, {"link", mm(f.link)}, {"total", mm(in.plan.total())},
          {"duration", rounded(f.duration, kPerSecond)}, {"complete", in.plan.complete()},
          {"rows", in.trajectory_rows}, {"rows_shown", in.rows.size()}};
}

json plan_json(const ViewPlan& p) {
  json j;
  j["loops"] = json::array();
  for (const exporters::PlanFileLoop& l : p.file.loops)
    j["loops"].push_back({{"part", l.part}, {"hole", l.hole}, {"pts", flat(l.points)}});
  j["closure"] = json::array();
  for (const Polyline& c : p.file.closure) j["closure"].push_back(flat(c));
  j["sections"] = json::array();
  for (const ViewSection& s : p.sections)
    j["sections"].push_back({{"id", s.id}, {"loop", s.loop}, {"type", std::string(1, s.type)},
                             {"s0", mm(s.s0)}, {"s1", mm(s.s1)}, {"length", mm(s.length)}, {"order", s.order},
                             {"direction", s.direction}, {"time", rounded(s.time, kPerSecond)}, {"pts", flat(s.points)}});
  j["links"] = json::array();
  for (const ViewLink& l : p.links)
    j["links"].push_back({{"id", l.id}, {"kind", l.kind}, {"from", l.from_section}, {"to", l.to_section},
                          {"length", mm(l.length)}, {"t0", rounded(l.t0, kPerSecond)},
                          {"t1", rounded(l.t1, kPerSecond)}, {"pts", flat(l.points)}});
  j["unreachable"] = json::array();
  for (const exporters::PlanFileUnreachable& u : p.file.unreachable)
    j["unreachable"].push_back({{"loop", u.loop}, {"s0", mm(u.s0)}, {"s1", mm(u.s1)}, {"length", mm(u.length)},
                                {"reason", u.reason}, {"pilot_hole", u.pilot_hole ? point(*u.pilot_hole) : json()},
                                {"relief_cut", flat(u.relief_cut)}, {"pts", flat(u.points)}});
  j["pilot_holes"] = json::array();
  for (const exporters::PlanFilePilotHole& h : p.file.pilot_holes)
    j["pilot_holes"].push_back({{"loop", h.loop}, {"at", point(h.at)}, {"blade", h.blade ? point(*h.blade) : json()}});
  return j;
}

json trajectory_json(const ViewInput& in) {
  if (!in.has_trajectory) return nullptr;
  json t = json::array(), x = json::array(), y = json::array(), th = json::array(), v = json::array();
  json dir = json::array(), cut = json::array(), sec = json::array();
  std::string kind;
  for (const auto& r : in.rows) {
    t.push_back(rounded(r.t, kPerSecond)), x.push_back(mm(r.x)), y.push_back(mm(r.y));
    th.push_back(rounded(r.theta, kPerRadian)), v.push_back(rounded(r.v, kPerSpeed));
    dir.push_back(r.dir), cut.push_back(r.cut), sec.push_back(r.section), kind.push_back(r.kind);
  }
  return {{"t", t}, {"x", x}, {"y", y}, {"th", th}, {"v", v}, {"dir", dir}, {"cut", cut}, {"sec", sec}, {"kind", kind}};
}

json stops_json(const std::vector<ViewStop>& stops) {
  json a = json::array();
  for (const ViewStop& s : stops)
    a.push_back({{"t0", rounded(s.t0, kPerSecond)}, {"t1", rounded(s.t1, kPerSecond)}, {"x", mm(s.at.x)},
                 {"y", mm(s.at.y)}, {"reversal", s.reversal}});
  return a;
}

json run_json(const ViewInput& in) {
  if (!in.run) return nullptr;
  const RunLog& log = *in.run;
  json t = json::array(), x = json::array(), y = json::array(), th = json::array();
  json xr = json::array(), yr = json::array(), thr = json::array(), e = json::array(), p = json::array(), st = json::array();
  bool has_ref = false;
  for (const RunSample& s : in.run_samples) {
    t.push_back(rounded(s.t, kPerSecond)), x.push_back(mm(s.x)), y.push_back(mm(s.y));
    th.push_back(rounded(s.theta, kPerRadian)), e.push_back(mm(s.cross_track));
    p.push_back(rounded(s.progress, kPerSecond)), st.push_back(s.status);
    has_ref = has_ref || s.has_ref;
    xr.push_back(mm(s.x_ref)), yr.push_back(mm(s.y_ref)), thr.push_back(rounded(s.theta_ref, kPerRadian));
  }
  json worst = json::array();
  for (const WorstSpot& w : log.worst)
    worst.push_back({{"t", rounded(w.t, kPerSecond)}, {"progress", rounded(w.progress, kPerSecond)},
                     {"x", mm(w.at.x)}, {"y", mm(w.at.y)}, {"e", mm(w.cross_track)}});
  json j = {{"kind", log.kind == RunLogKind::KerfRun ? "kerf-run log" : "kerf-sim truth log"},
            {"file", log.file}, {"stopped", log.stopped}, {"statuses", log.statuses}, {"rows", log.samples.size()},
            {"t", t}, {"x", x}, {"y", y}, {"th", th}, {"e", e}, {"p", p}, {"st", st}, {"has_ref", has_ref}, {"worst", worst}};
  if (has_ref) j["xr"] = xr, j["yr"] = yr, j["thr"] = thr;
  return j;
}

}  // namespace

std::string view_data_json(const ViewInput& in) {
  json j = plan_json(in.plan);
  j["format"] = "kerf-view";
  j["version"] = 1;
  j["summary"] = summary_json(in);
  json warnings = in.plan.file.warnings;
  for (const std::string& w : in.plan.warnings) warnings.push_back(w);
  for (const std::string& w : in.warnings) warnings.push_back(w);
  j["warnings"] = warnings;
  j["palette"] = palette_json();
  j["traj"] = trajectory_json(in);
  j["stops"] = stops_json(in.stops);
  j["run"] = run_json(in);
  // Names from a drawing (a file or layer name in a warning) may not be UTF-8: replace the bad
  // bytes rather than refuse the page.
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

}  // namespace kerf::view
