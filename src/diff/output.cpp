// Text and JSON forms of the figures (output.hpp).
#include "diff/output.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace kerf::diff {
namespace {

using Json = nlohmann::ordered_json;  // keys in the order written: overall figures first

constexpr double kDegPerRad = 180.0 / M_PI;

std::string format(const char* f, double a) {
  char buf[96];
  std::snprintf(buf, sizeof buf, f, a);
  std::string s = buf;
  // A value that rounds to zero prints without a sign: "-0.000" reads as a wrong sign.
  const bool zero = s.find_first_of("123456789") == std::string::npos;
  if (zero && !s.empty() && (s[0] == '-' || s[0] == '+')) s.erase(0, 1);
  return s;
}

Json figures_json(const ErrorFigures& f) {
  return Json{{"max", f.max}, {"rms", f.rms}, {"p95", f.p95}, {"mean", f.mean}, {"rows", f.rows}};
}

Json set_json(const ErrorSet& s) {
  return Json{{"cross_track", figures_json(s.cross_track)},
              {"along_track", figures_json(s.along_track)},
              {"heading", figures_json(s.heading)}};
}

const char* direction_name(int dir) { return dir > 0 ? "forward" : dir < 0 ? "reverse" : "stopped"; }

Json run_json(const RunFigures& run) {
  Json statuses = Json::object();
  for (size_t i = 0; i < kRunStatusCount; ++i)
    if (run.statuses[i] > 0) statuses[status_name(static_cast<RunStatus>(i))] = run.statuses[i];
  Json stops = Json::array();
  for (const StopNote& s : run.stops) stops.push_back({{"reason", s.reason}, {"message", s.message}});
  return Json{{"statuses", statuses},
              {"stops", stops},
              {"solves", run.solves},
              {"solve_ms", {{"p50", run.solve_p50_ms}, {"p99", run.solve_p99_ms}}}};
}

Json worst_json(const std::vector<WorstSpot>& worst) {
  Json out = Json::array();
  for (const WorstSpot& w : worst)
    out.push_back({{"t", w.t},
                   {"plan_t", w.plan_t},
                   {"x", w.x},
                   {"y", w.y},
                   {"plan_x", w.px},
                   {"plan_y", w.py},
                   {"cross_track", w.cross_track},
                   {"section", w.section},
                   {"kind", std::string(1, w.kind)},
                   {"direction", direction_name(w.dir)}});
  return out;
}

// One line of figures: "max 2.000 mm  rms 1.000 mm  p95 1.900 mm  mean -0.500 mm".
std::string line_of(const ErrorFigures& f, double scale, const char* unit, const char* number) {
  if (f.rows == 0) return "no rows";
  const std::string n = std::string(number) + " " + unit;
  return "max " + format(n.c_str(), f.max * scale) + "  rms " + format(n.c_str(), f.rms * scale) + "  p95 " +
         format(n.c_str(), f.p95 * scale) + "  mean " + format(("%+" + n.substr(1)).c_str(), f.mean * scale);
}

void set_lines(std::string& out, const std::string& indent, const ErrorSet& s) {
  out += indent + "cross-track  " + line_of(s.cross_track, 1.0, "mm", "%.3f") + "\n";
  out += indent + "along-track  " + line_of(s.along_track, 1.0, "s", "%.3f") + "\n";
  out += indent + "heading      " + line_of(s.heading, kDegPerRad, "deg", "%.2f") + "\n";
}

// One line per group: the cross-track figures, and the peaks of lag and heading.
std::string group_line(const std::string& name, const ErrorSet& s) {
  return "  " + name + " (" + std::to_string(s.cross_track.rows) + " rows): cross-track max " +
         format("%.3f", s.cross_track.max) + " rms " + format("%.3f", s.cross_track.rms) + " p95 " +
         format("%.3f mm", s.cross_track.p95) + "; lag max " + format("%.3f s", s.along_track.max) + "; heading max " +
         format("%.2f deg", s.heading.max * kDegPerRad) + "\n";
}

void group_text(std::string& out, const DiffResult& r) {
  for (const KindFigures& k : r.kinds) out += group_line("kind " + std::string(1, k.kind), k.errors);
  if (r.forward.cross_track.rows > 0) out += group_line("forward", r.forward);
  if (r.reverse.cross_track.rows > 0) out += group_line("reverse", r.reverse);
  for (const SectionFigures& s : r.sections)
    out += group_line("section " + std::to_string(s.id) + " " + std::string(1, s.kind), s.errors);
}

void run_text(std::string& out, const RunFigures& run) {
  out += "  statuses:";
  for (size_t i = 0; i < kRunStatusCount; ++i)
    if (run.statuses[i] > 0)
      out += std::string(" ") + status_name(static_cast<RunStatus>(i)) + " " + std::to_string(run.statuses[i]);
  out += "\n";
  for (const StopNote& s : run.stops) out += "  stopped: " + s.reason + (s.message.empty() ? "" : ": " + s.message) + "\n";
  if (run.solves > 0)
    out += "  solve time: p50 " + format("%.2f ms", run.solve_p50_ms) + ", p99 " + format("%.2f ms", run.solve_p99_ms) +
           " (" + std::to_string(run.solves) + " solves)\n";
}

}  // namespace

const char* log_kind_name(LogKind kind) { return kind == LogKind::Run ? "run" : "truth"; }

DiffSource source_of(const PlanPath& plan, const std::string& plan_file, const Log& log) {
  DiffSource s;
  s.plan_file = plan_file;
  s.log_file = log.path;
  s.log_kind = log.kind;
  s.plan_rows = plan.rows().size();
  s.plan_length_mm = plan.length();
  s.plan_duration_s = plan.duration();
  s.program_sha256 = log.program_sha256;
  return s;
}

std::string diff_json(const DiffSource& src, const DiffResult& r, const std::optional<ErrorLimit>& limit) {
  Json j;
  j["cross_track"] = figures_json(r.overall.cross_track);
  j["along_track"] = figures_json(r.overall.along_track);
  j["heading"] = figures_json(r.overall.heading);
  Json sections = Json::array();
  for (const SectionFigures& s : r.sections) {
    Json e = {{"id", s.id}, {"kind", std::string(1, s.kind)}};
    e.update(set_json(s.errors));
    sections.push_back(e);
  }
  j["sections"] = sections;
  Json kinds = Json::array();
  for (const KindFigures& k : r.kinds) {
    Json e = {{"kind", std::string(1, k.kind)}};
    e.update(set_json(k.errors));
    kinds.push_back(e);
  }
  j["kinds"] = kinds;
  j["forward"] = set_json(r.forward);
  j["reverse"] = set_json(r.reverse);
  if (r.radial) {
    Json radial = {{"centre", {r.radial->circle.cx, r.radial->circle.cy}}, {"radius", r.radial->circle.radius}};
    radial.update(figures_json(r.radial->error));
    j["radial"] = radial;
  } else {
    j["radial"] = nullptr;
  }
  const CoverageFigures& c = r.coverage;
  j["coverage"] = {{"tolerance", c.tolerance_mm}, {"planned", c.planned_mm}, {"covered", c.covered_mm},
                   {"fraction", c.fraction},      {"reached", c.reached_mm}};
  j["time"] = {{"run", r.time.run_s}, {"plan", r.time.plan_s}, {"arrived", r.time.arrived}, {"log_span", r.time.log_span_s}};
  j["worst"] = worst_json(r.worst);
  j["run"] = r.run ? run_json(*r.run) : Json(nullptr);
  j["plan"] = {{"file", src.plan_file}, {"rows", src.plan_rows}, {"length", src.plan_length_mm}, {"duration", src.plan_duration_s}};
  j["log"] = {{"file", src.log_file}, {"kind", log_kind_name(src.log_kind)}, {"rows", r.log_rows}, {"matched", r.matched_rows}};
  j["max_error"] = limit ? Json{{"limit", limit->limit_mm}, {"exceeded", limit->exceeded}} : Json(nullptr);
  j["warnings"] = r.warnings;
  return j.dump(2) + "\n";
}

std::string diff_text(const DiffSource& src, const DiffResult& r, const std::optional<ErrorLimit>& limit) {
  std::string out = "kerf diff: " + src.log_file + " (" +
                    (src.log_kind == LogKind::Run ? "kerf-run log" : "kerf-sim truth log") + ", " +
                    std::to_string(r.log_rows) + " rows, " + std::to_string(r.matched_rows) + " with a pose) against " +
                    src.plan_file + " (" + std::to_string(src.plan_rows) + " rows, " +
                    format("%.1f mm, ", src.plan_length_mm) + format("%.1f s)", src.plan_duration_s) + "\n";
  out += "  overall (cross-track left of the planned heading +, lag behind the plan +)\n";
  set_lines(out, "    ", r.overall);
  if (r.radial) {
    const Circle& c = r.radial->circle;
    out += "  radial about (" + format("%.3f", c.cx) + ", " + format("%.3f", c.cy) + ") r " + format("%.3f mm", c.radius) +
           " (outside +): " + line_of(r.radial->error, 1.0, "mm", "%.3f") + "\n";
  }
  const CoverageFigures& cov = r.coverage;
  out += "  coverage " + format("%.1f %%", 100.0 * cov.fraction) + " of " + format("%.1f mm", cov.planned_mm) +
         " of plan travel within " + format("%.2f mm", cov.tolerance_mm) + "; reached " +
         format("%.1f mm", cov.reached_mm) + "\n";
  out += "  time: run " + format("%.2f s", r.time.run_s) + ", plan " + format("%.2f s", r.time.plan_s) +
         (r.time.plan_s > 0.0 ? format(" (%.3fx)", r.time.run_s / r.time.plan_s) : "") +
         (r.time.arrived ? ", reached the end" : ", did not reach the end") + "\n";
  for (size_t i = 0; i < r.worst.size(); ++i) {
    const WorstSpot& w = r.worst[i];
    out += "  worst " + std::to_string(i + 1) + ": " + format("%+.3f mm", w.cross_track) + " at t " + format("%.2f s", w.t) +
           " (" + format("%.1f", w.x) + ", " + format("%.1f", w.y) + ") mm, " +
           (w.section >= 0 ? "section " + std::to_string(w.section) + " " : std::string("link ")) + "(" +
           std::string(1, w.kind) + ", " + direction_name(w.dir) + ")\n";
  }
  if (r.run) run_text(out, *r.run);
  group_text(out, r);
  if (limit)
    out += "  max error " + format("%.3f mm: ", limit->limit_mm) + (limit->exceeded ? "EXCEEDED" : "within") + "\n";
  return out;
}

}  // namespace kerf::diff
