// Building a ReportInput: from an in-memory Plan, or from S.plan.json + S.traj.csv.
#include <cmath>
#include <filesystem>
#include <map>

#include "exporters/loop_arc.hpp"
#include "exporters/plan_json_read.hpp"
#include "exporters/report.hpp"
#include "formats/drawing.hpp"

namespace kerf::exporters {
namespace {

using geometry::Point;
using geometry::Polyline;

// ---- plan.json (read by exporters/plan_json_read.hpp) ----

Point point(PlanXy p) { return {p.x, p.y}; }

Polyline polyline(const PlanXyLine& line) {
  Polyline out;
  out.reserve(line.size());
  for (const auto& p : line) out.push_back(point(p));
  return out;
}

void copy_summary(const PlanFile& f, ReportSummary& s) {
  s = ReportSummary{f.source_file, f.units, f.tool, f.kerf_version,
                    f.rmin, f.feed, f.kerf,
                    f.cutting, f.reversing, f.link,
                    f.duration, f.unreachable.empty(), f.warnings};
}

void copy_plan_file(const PlanFile& f, ReportInput& in) {
  copy_summary(f, in.summary);
  if (f.has_geometry) {
    for (const auto& l : f.loops) in.loops.push_back({polyline(l.points), l.part, l.hole});
    for (const auto& c : f.closure) in.closure.push_back(polyline(c));
  } else {
    in.summary.warnings.push_back("plan.json has no loop geometry: the target curve was not drawn from it");
  }
  for (const auto& p : f.parts) in.parts.push_back({p.outer, p.holes});
  for (const auto& c : f.sections)
    in.sections.push_back({c.id, c.loop, c.type, c.s0, c.s1, c.length, c.order, c.direction, 0.0});
  for (const auto& l : f.links) in.links.push_back({l.id, l.kind, l.from_section, l.to_section, l.length});
  for (const auto& u : f.unreachable) {
    ReportUnreachable r{u.loop, u.s0, u.s1, u.length, polyline(u.points), std::nullopt, polyline(u.relief_cut), u.reason};
    if (u.pilot_hole) r.pilot_hole = point(*u.pilot_hole);
    in.unreachable.push_back(std::move(r));
  }
  for (const auto& h : f.pilot_holes) in.pilot_holes.push_back({h.loop, point(h.at), h.used});
}

}  // namespace

ReportInput report_input(const planner::Plan& plan, const formats::Trajectory& trajectory,
                         const PlanSource& source) {
  ReportInput in;
  ReportSummary& s = in.summary;
  s.source_file = source.file;
  s.units = source.units;
  s.tool = source.tool;
  s.kerf_version = KERF_VERSION;
  s.rmin = plan.config.rmin;
  s.kerf = plan.config.kerf;
  s.feed = source.feed;
  s.cutting = plan.cutting_length();
  s.reversing = plan.reversing_length();
  s.link = plan.link_length();
  s.duration = source.duration;
  s.complete = plan.unreachable.empty();
  s.warnings = plan.warnings;
  for (const auto& l : plan.target.loops) in.loops.push_back({l.points, l.part, l.is_hole()});
  for (const auto& p : plan.target.parts) in.parts.push_back({p.outer, p.holes});
  in.closure = plan.closure;
  for (const auto& sec : plan.sections)
    in.sections.push_back({sec.id, sec.loop, planner::to_char(sec.type), sec.s0, sec.s1, sec.length, sec.order,
                           sec.direction, 0.0});
  for (const auto& l : plan.links) in.links.push_back({l.id, planner::to_string(l.kind), l.from_section, l.to_section, l.length});
  for (const auto& u : plan.unreachable)
    in.unreachable.push_back({u.loop, u.s0, u.s1, u.length, u.points, u.pilot_hole, u.relief_cut, u.reason});
  for (const auto& p : plan.pilot_holes) in.pilot_holes.push_back({p.loop, p.at, p.used});
  add_trajectory(in, trajectory);
  if (s.duration <= 0.0 && !trajectory.rows.empty()) s.duration = trajectory.rows.back().t - trajectory.rows.front().t;
  return in;
}

void add_trajectory(ReportInput& in, const formats::Trajectory& traj) {
  in.runs.clear();
  for (auto& s : in.sections) s.time = 0.0;
  const auto& rows = traj.rows;
  std::map<int, size_t> index;  // section id -> position, for long trajectories
  for (size_t i = 0; i < in.sections.size(); ++i) index[in.sections[i].id] = i;
  // A stop row (dir 0) belongs to the motion that follows it: the segment from row i to
  // row i+1 takes row i's state unless row i is stopped.
  auto same = [](const ReportRun& r, const formats::TrajectoryRow& row) {
    return r.kind == row.kind && r.section == row.section && r.direction == row.dir && r.cut == row.cut;
  };
  for (size_t i = 0; i + 1 < rows.size(); ++i) {
    const auto& a = rows[i];
    const auto& b = rows[i + 1];
    const auto& state = a.dir != 0 ? a : b;
    const double dt = b.t - a.t;
    if (const auto it = index.find(state.section); state.section >= 0 && dt > 0.0 && it != index.end())
      in.sections[it->second].time += dt;
    const Point pa{a.x, a.y}, pb{b.x, b.y};
    if (state.dir == 0 || pa == pb) continue;
    if (in.runs.empty() || !same(in.runs.back(), state) || in.runs.back().points.back() != pa) {
      ReportRun run;
      run.kind = state.kind;
      run.section = state.section;
      run.direction = state.dir;
      run.cut = state.cut;
      run.points.push_back(pa);
      in.runs.push_back(std::move(run));
    }
    in.runs.back().points.push_back(pb);
  }
}

ReportInput read_report_input(const std::string& path) {
  ReportInput in;
  copy_plan_file(read_plan_file(path), in);
  ReportSummary& s = in.summary;
  const std::string traj = plan_file_beside(path, ".traj.csv");
  if (std::filesystem::exists(traj)) {
    add_trajectory(in, formats::read_trajectory(traj));
  } else {
    s.warnings.push_back("no trajectory " + std::filesystem::path(traj).filename().string() +
                         " beside the plan: the path is not drawn");
  }
  return in;
}

Point point_at(const Polyline& loop, double s) { return loop_arc::point_at(loop, s); }

Polyline stretch(const Polyline& loop, double s0, double s1, double length) {
  return loop_arc::stretch(loop, s0, s1, length);
}

}  // namespace kerf::exporters
