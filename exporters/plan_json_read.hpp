// Reading a saved plan summary, S.plan.json (docs/formats.md), into plain value types: the one
// reader behind `kerf report` (exporters/report_input.cpp) and `kerf view`
// (src/view/view_plan.cpp), so both accept and reject the same files with the same errors.
// It checks the file's shape and names the file and entity in every error; it does NOT know
// the planner or CGAL (kerf_view links it and must not link them), cut section stretches out
// of loops, or read the trajectory.
//
// Use: read_plan_file(path) (or parse_plan_file(text, where)), then copy what you need into
// your own types; plan_file_beside(path, ".traj.csv") names the files kept beside it.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace kerf::exporters {

struct PlanXy {
  double x = 0.0, y = 0.0;  // mm
};
using PlanXyLine = std::vector<PlanXy>;

struct PlanFileLoop {
  int part = -1;
  bool hole = false;
  PlanXyLine points;  // closed (first point not repeated); empty without "geometry"
};

struct PlanFilePart {
  int outer = -1;
  std::vector<int> holes;
};

struct PlanFileSection {
  int id = 0, loop = 0;
  char type = 'O';                          // O C I S, checked
  double s0 = 0.0, s1 = 0.0, length = 0.0;  // mm of arc length on the loop; s1 < s0 wraps
  int order = -1;                           // cutting order, -1 never cut
  int direction = 0;                        // +1 along the loop, -1 against, 0 not followed
};

struct PlanFileLink {
  int id = 0;
  std::string kind;  // plan.json's word: direct, dubins, double_dubins, search, travel
  int from_section = -1, to_section = -1;
  double length = 0.0;  // mm
};

struct PlanFileUnreachable {
  int loop = 0;
  double s0 = 0.0, s1 = 0.0, length = 0.0;  // mm
  PlanXyLine points;
  std::optional<PlanXy> pilot_hole;  // proposed remedy
  PlanXyLine relief_cut;             // proposed remedy
  std::string reason;
};

struct PlanFilePilotHole {
  int loop = 0;
  PlanXy at;                    // centre
  std::optional<PlanXy> blade;  // where the blade goes in
  bool used = false;
};

struct PlanFile {
  std::string source_file, units, tool, kerf_version;
  double rmin = 0.0, feed = 0.0, kerf = 0.0;                  // mm, mm/s, mm
  double cutting = 0.0, reversing = 0.0, link = 0.0;          // mm of blade travel
  std::optional<double> total;                                // mm, when the file gives it
  double duration = 0.0;                                      // s
  std::vector<std::string> warnings;                          // the file's own
  bool has_geometry = false;  // false: loops carry part and hole only, closure is empty
  std::vector<PlanFileLoop> loops;
  std::vector<PlanFilePart> parts;
  std::vector<PlanXyLine> closure;
  std::vector<PlanFileSection> sections;
  std::vector<PlanFileLink> links;
  std::vector<PlanFileUnreachable> unreachable;
  std::vector<PlanFilePilotHole> pilot_holes;
};

// Parses plan.json text; `where` names it in errors (e.g. its path). Throws
// formats::InputError for anything that is not a version 1 kerf plan summary.
PlanFile parse_plan_file(const std::string& json_text, const std::string& where);

// Reads and parses a plan.json file. Throws formats::InputError (also when it cannot be opened).
PlanFile read_plan_file(const std::string& path);

// The file kept beside S.plan.json with another ending, e.g. (".traj.csv") gives S.traj.csv;
// a path not ending in .plan.json has its extension replaced.
std::string plan_file_beside(const std::string& plan_json_path, const std::string& ending);

}  // namespace kerf::exporters
