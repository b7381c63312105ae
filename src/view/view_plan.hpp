// What the viewer shows of a plan (docs/report.md, "Viewer"): plan.json read into plain value
// types, with each section's stretch of its loop already cut out as a polyline. It reads
// kerf's own file only: no planner, no CGAL, nothing is planned again.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace kerf::view {

struct Xy {
  double x = 0.0, y = 0.0;  // mm
};
using Polyline = std::vector<Xy>;

// A section type or a stretch of the blade's path; the letters are those of plan.json and the
// trajectory's `kind` column.
enum class PathKind : char { Outside = 'O', Convex = 'C', Interior = 'I', SawTooth = 'S', Link = 'L' };

struct ViewLoop {
  Polyline points;  // closed (first point not repeated), as the Outline orients it
  int part = -1;
  bool hole = false;
};

struct ViewSection {
  int id = 0, loop = 0;
  PathKind type = PathKind::Outside;
  double s0 = 0.0, s1 = 0.0, length = 0.0;  // mm of arc length on the loop; s1 < s0 wraps
  int order = -1;                           // cutting order, -1 never cut
  int direction = 0;                        // +1 along the loop, -1 against, 0 not followed
  double time = 0.0;                        // s of trajectory rows on this section
  Polyline points;                          // the stretch of the loop it covers
};

struct ViewLink {
  int id = 0;
  std::string kind;  // plan.json's word: direct, dubins, double_dubins, search, travel
  int from_section = -1, to_section = -1;
  double length = 0.0;  // mm
  // Filled from the trajectory's link rows (empty when no rows match it); t0 < 0: no rows.
  Polyline points;
  double t0 = -1.0, t1 = -1.0;  // s
};

struct ViewUnreachable {
  int loop = 0;
  double s0 = 0.0, s1 = 0.0, length = 0.0;  // mm
  Polyline points;
  std::optional<Xy> pilot_hole;  // proposed remedy
  Polyline relief_cut;           // proposed remedy
  std::string reason;
};

struct ViewPilotHole {
  int loop = 0;
  Xy at;                    // centre
  std::optional<Xy> blade;  // where the blade goes in
};

struct ViewPlan {
  std::string source_file, units, tool, kerf_version;
  double rmin = 0.0, feed = 0.0, kerf = 0.0;                        // mm, mm/s, mm
  double cutting = 0.0, reversing = 0.0, link = 0.0, total = 0.0;  // mm of blade travel
  double duration = 0.0;                                            // s
  bool complete = true;
  std::vector<std::string> warnings;
  std::vector<ViewLoop> loops;
  std::vector<Polyline> closure;
  std::vector<ViewSection> sections;
  std::vector<ViewLink> links;
  std::vector<ViewUnreachable> unreachable;
  std::vector<ViewPilotHole> pilot_holes;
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
