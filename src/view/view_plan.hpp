// What the viewer shows of a plan (docs/report.md, "Viewer"): plan.json as its one reader
// (exporters/plan_json_read.hpp) gives it, with each section's stretch of its loop already cut
// out as a polyline. It reads kerf's own file only: no planner, no CGAL, nothing is planned
// again. The page's data block names its own fields (view_json.cpp), so it does not follow the
// reader's structs.
#pragma once

#include <string>
#include <vector>

#include "exporters/plan_json_read.hpp"

namespace kerf::view {

using Xy = exporters::PlanXy;            // mm
using Polyline = exporters::PlanXyLine;

// A section as read (its type is plan.json's letter, as in the trajectory's `kind` column),
// with what the page adds to it.
struct ViewSection : exporters::PlanFileSection {
  double time = 0.0;  // s of trajectory rows on this section
  Polyline points;    // the stretch of the loop it covers
};

// A link as read, with its path from the trajectory's link rows (empty when no rows match it;
// t0 < 0: no rows).
struct ViewLink : exporters::PlanFileLink {
  Polyline points;
  double t0 = -1.0, t1 = -1.0;  // s
};

struct ViewPlan {
  exporters::PlanFile file;           // as read, but with no loops when it has no geometry
  std::vector<ViewSection> sections;  // file.sections one for one, extended
  std::vector<ViewLink> links;        // file.links one for one, extended
  std::vector<std::string> warnings;  // the viewer's about the file (after the file's own)

  double total() const { return file.total.value_or(file.cutting + file.reversing + file.link); }  // mm
  bool complete() const { return file.unreachable.empty(); }
};

// Parses plan.json text (`where` names it in errors, e.g. its path). A plan without
// `geometry` is read with no loops and a warning. Throws formats::InputError.
ViewPlan parse_view_plan(const std::string& json_text, const std::string& where);

// Reads and parses a plan.json file. Throws formats::InputError.
ViewPlan read_view_plan(const std::string& path);

// The stretch of a closed loop from arc length s0 to s1 (s1 < s0 wraps past the first
// vertex; s1 == s0 with a length over half the loop is the whole loop), as a polyline with
// both ends on it: exporters/loop_arc.hpp, the rule the plan report draws by.
Polyline loop_stretch(const Polyline& loop, double s0, double s1, double length);

}  // namespace kerf::view
